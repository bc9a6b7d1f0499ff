// particles_csv.h — the particles of a case from a CSV file (`particles_file`).
//
// Header: id,material,radius,x,y,z with, optionally, vx,vy,vz,wx,wy,wz (in any
// order; unknown columns are refused). One particle a line; numbers in SI units.
// RFC 4180 quoting ("glass", "" for a quote inside quotes, commas inside
// quotes; header names too), LF or CRLF line ends and a UTF-8 byte-order mark
// as the file's first bytes are read; a value never spans lines (a quote open
// at the end of its line is refused). cases/README.md (particles_file).
#pragma once

#include <istream>
#include <string>
#include <vector>

#include "case.h"

namespace demv {

/// Reads `path`; every error is a CaseError naming the file, the line and the
/// column, and what would have been valid.
std::vector<CaseParticle> read_particles_csv(const std::string& path);

/// Same, from a stream (`path` names it in errors).
std::vector<CaseParticle> parse_particles_csv(std::istream& in, const std::string& path);

}  // namespace demv
