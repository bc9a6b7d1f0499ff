// case_error.h — the one error type of bad input: names the file, the field and
// what would have been valid.
#pragma once

#include <stdexcept>
#include <string>

namespace demv {

class CaseError : public std::runtime_error {
 public:
  CaseError(const std::string& file, const std::string& field, const std::string& problem)
      : std::runtime_error(file + ": " + (field.empty() ? std::string() : "field '" + field + "': ") + problem),
        file_(file),
        field_(field),
        problem_(problem) {}
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string file_, field_, problem_;
};

}  // namespace demv
