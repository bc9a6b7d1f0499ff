// json_writer.h — a minimal JSON emitter (objects, arrays, numbers with 17
// significant digits, YAML subtrees echoed as JSON).
#pragma once

#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace demv {

class JsonWriter {
 public:
  void begin_object() { open('{'); }
  void end_object() { close('}'); }
  void begin_array() { open('['); }
  void end_array() { close(']'); }
  void key(const std::string& k);
  void string(std::string_view s);
  void number(double v);
  void integer(long v);
  void boolean(bool b);
  void null();
  /// A YAML node as JSON: scalars that read as numbers become numbers,
  /// true/false booleans, null/~ null, the rest strings.
  void yaml(const YAML::Node& n);
  const std::string& str() const { return out_; }

 private:
  void open(char c);
  void close(char c);
  void value_prefix();
  void raw(const std::string& s);
  std::string out_;
  std::vector<bool> first_;  // per open container: no element written yet
  bool after_key_ = false;
};

}  // namespace demv
