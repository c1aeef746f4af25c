#include "report/gnuplot.hpp"

#include <cstdlib>

#include "report/atomic_file.hpp"

namespace smctune {

std::string gnuplot_quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'') out += "''";
    else out += c;
  }
  return out + "'";
}

namespace {
// A POSIX shell word: the text in single quotes, each ' written as '\''.
std::string shell_quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'') out += "'\\''";
    else out += c;
  }
  return out + "'";
}
}  // namespace

bool render_gnuplot(const std::filesystem::path& script_path, const std::string& script) {
  write_file_atomic(script_path, script);
  const std::filesystem::path dir = script_path.has_parent_path() ? script_path.parent_path() : ".";
  const std::string command = "cd " + shell_quote(dir.string()) + " && gnuplot " +
                              shell_quote(script_path.filename().string()) + " > /dev/null 2>&1";
  return std::system(command.c_str()) == 0;
}

}  // namespace smctune
