#pragma once
// Figures: smctune writes the data (CSV) and a gnuplot script beside each figure and
// runs gnuplot (Debian gnuplot-nox: pngcairo and svg terminals, headless), so a user can
// restyle any figure by editing the script and running `gnuplot name.gp`.
#include <filesystem>
#include <string>

namespace smctune {

/// Writes `script` to `<stem>.gp` and runs gnuplot on it in the script's directory; the
/// script is expected to write `<stem>.png` / `<stem>.svg`. Returns false (and leaves
/// the script in place) when gnuplot is missing or fails; never throws for that.
bool render_gnuplot(const std::filesystem::path& script_path, const std::string& script);

/// A complete script drawing `body` twice, into <stem>.png (pngcairo) and <stem>.svg, at
/// width x height pixels; `note` is appended to the "Regenerate with" comment line.
std::string png_and_svg_script(const std::string& stem, int width, int height, const std::string& body,
                               const std::string& note = "");

/// Quotes a path for a gnuplot string literal.
std::string gnuplot_quote(const std::string& text);

}  // namespace smctune
