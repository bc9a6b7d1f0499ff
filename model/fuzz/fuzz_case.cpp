// fuzz_case.cpp — libFuzzer target: the case-file reader with --set overrides
// (model/case/case.cpp), then the resolved case (demv resolve) and the scene.
//
// Input: the case file's text, then any number of `key.path=value` overrides,
// each after a NUL byte. A refusal is a CaseError; anything else that escapes
// (another exception, a signal, a sanitizer report, a time-out) is a finding.
// Built and run by scripts/fuzz.sh.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <typeinfo>
#include <string>
#include <vector>

#include "model/app/resolved_case.h"
#include "model/case/case.h"
#include "model/case/case_error.h"
#include "model/case/case_to_scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string all(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> pieces;
  std::size_t start = 0;
  while (true) {
    const std::size_t nul = all.find('\0', start);
    pieces.push_back(all.substr(start, nul == std::string::npos ? std::string::npos : nul - start));
    if (nul == std::string::npos) break;
    start = nul + 1;
  }
  const std::string text = pieces.front();
  const std::vector<std::string> overrides(pieces.begin() + 1, pieces.end());
  try {
    // a folder that does not exist: a relative particles_file names no real file
    const demv::Case c = demv::parse_case(text, "/nonexistent-demv-fuzz/case.yaml", overrides);
    const std::string json = demv::resolved_case_json(c);
    if (json.empty()) std::abort();
    demv::Scene s = demv::make_scene(c);
    (void)s;
  } catch (const demv::CaseError&) {
    return 0;  // refused with a message: what hostile input should get
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_case: escaped as %s, not a CaseError: %s\n", typeid(e).name(), e.what());
    std::abort();
  }
  return 0;
}
