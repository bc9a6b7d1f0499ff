// fuzz_particles_csv.cpp — libFuzzer target: the particles CSV reader
// (model/case/particles_csv.cpp). A refusal is a CaseError; anything else that
// escapes is a finding. Built and run by scripts/fuzz.sh.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <sstream>
#include <string>
#include <typeinfo>

#include "model/case/case_error.h"
#include "model/case/particles_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const auto particles = demv::parse_particles_csv(in, "fuzz.csv");
    if (particles.empty()) std::abort();  // the reader promises at least one
  } catch (const demv::CaseError&) {
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_particles_csv: escaped as %s, not a CaseError: %s\n", typeid(e).name(), e.what());
    std::abort();
  }
  return 0;
}
