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

std::string png_and_svg_script(const std::string& stem, int width, int height, const std::string& body,
                               const std::string& note) {
  const std::string size = " size " + std::to_string(width) + "," + std::to_string(height) + " noenhanced\n";
  return "# Regenerate with: gnuplot " + stem + ".gp" + (note.empty() ? "" : " " + note) + "\n" +
         "set terminal pngcairo" + size + "set output '" + stem + ".png'\n" + body +
         "set terminal svg" + size + "set output '" + stem + ".svg'\n" + body + "unset output\n";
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
