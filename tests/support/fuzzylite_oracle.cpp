#include "support/fuzzylite_oracle.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace percept::testsupport {

std::string fuzzylite_program() { return PERCEPT_FUZZYLITE; }
std::string fusion_fll_path() { return PERCEPT_FUSION_FLL; }

void write_fld(const std::string& path, const std::vector<OracleRow>& rows) {
  std::ofstream out(path);
  out << "cam_angle cam_dist ir_angle ir_dist d cam_ok ir_ok\n";
  char line[256];
  for (const OracleRow& r : rows) {
    std::snprintf(line, sizeof line, "%.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", r[0], r[1], r[2], r[3], r[4], r[5],
                  r[6]);
    out << line;
  }
  if (!out) throw std::runtime_error("cannot write " + path);
}

void run_fuzzylite(const std::string& fll, const std::string& fld_in, const std::string& fld_out) {
  const std::string program = fuzzylite_program();
  if (program.empty()) throw std::runtime_error("no fuzzylite program (apt-get install fuzzylite)");
  std::vector<std::string> args{program, "-i", fll, "-of", "fld", "-d", fld_in, "-o", fld_out,
                                "-decimals", "12", "-dheader", "true", "-dinputs", "false"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, program.c_str(), nullptr, nullptr, argv.data(), environ) != 0) {
    throw std::runtime_error("cannot start " + program);
  }
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("fuzzylite failed, status " + std::to_string(status));
  }
}

std::vector<OracleOut> read_fld_outputs(const std::string& fld_out) {
  std::ifstream in(fld_out);
  if (!in) throw std::runtime_error("cannot read " + fld_out);
  std::string line;
  std::getline(in, line);  // header
  std::vector<OracleOut> out;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string a, d;
    row >> a >> d;
    if (a.empty() || d.empty()) continue;
    out.push_back({std::stod(a), std::stod(d)});  // stod reads "nan"
  }
  return out;
}

}  // namespace percept::testsupport
