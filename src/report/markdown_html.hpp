#pragma once
// report.html from report.md: the Markdown (CommonMark with GitHub's table extension) is
// rendered by cmark-gfm (Debian libcmark-gfm-dev), and every image whose file exists
// under `base_dir` is embedded as a base64 data: URI, so the page stands alone (one file,
// no links to break). An image whose file is missing keeps its relative link.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace smctune {

/// RFC 4648 base64 (with '=' padding) of `bytes`.
std::string base64_encode(std::string_view bytes);

/// A complete HTML page (<!DOCTYPE html> ... </html>, UTF-8, a small inline style sheet)
/// titled `title`, its body rendered from `markdown`; images relative to `base_dir`.
std::string markdown_to_html(const std::string& markdown, const std::filesystem::path& base_dir,
                             const std::string& title);

/// The same with images looked up under each of `base_dirs` in turn (the first that has
/// the file): `smctune report` writes report/ into a staging folder while the verb's
/// figures stay in the run folder.
std::string markdown_to_html(const std::string& markdown, const std::vector<std::filesystem::path>& base_dirs,
                             const std::string& title);

}  // namespace smctune
