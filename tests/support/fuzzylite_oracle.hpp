#pragma once
// The fusion oracle: tests/oracle/fusion_rules.fll evaluated by Debian's
// `fuzzylite` program, run as a separate process (it is GPL-3: never
// linked). One row of inputs per line of a .fld file, in the FLL file's
// input order; the outputs (angle, distance) come back per row, NaN where
// no rule fired.

#include <array>
#include <string>
#include <vector>

namespace percept::testsupport {

// cam_angle cam_dist ir_angle ir_dist d cam_ok ir_ok
using OracleRow = std::array<double, 7>;
struct OracleOut {
  double angle, distance;
};

// The fuzzylite program found at configure time, or "" when there is none.
std::string fuzzylite_program();
// The FLL file in the source tree.
std::string fusion_fll_path();

void write_fld(const std::string& path, const std::vector<OracleRow>& rows);
// Runs `fuzzylite` on `fld_in` writing `fld_out`; throws std::runtime_error
// with its exit status on a failure.
void run_fuzzylite(const std::string& fll, const std::string& fld_in, const std::string& fld_out);
// Reads the outputs back (header line skipped, inputs not included).
std::vector<OracleOut> read_fld_outputs(const std::string& fld_out);

}  // namespace percept::testsupport
