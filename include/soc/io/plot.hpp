#pragma once
// Figures with gnuplot. A figure is a gnuplot script plus its data file, kept in
// the output folder next to the SVG and PNG it draws, so a figure can be
// restyled by editing the script and running `gnuplot fig5.gp` there.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "soc/io/csv.hpp"
#include "soc/io/names.hpp"

namespace soc {

/// A gnuplot string literal for `text` that no text can escape: single-quoted (gnuplot
/// expands neither backquotes nor macros nor backslashes there), a quote doubled, and
/// every control character (a newline would end the command) replaced by a space.
std::string gnuplot_quote(std::string_view text);

/// The distinct values of `column` in `table`, in order of appearance, each checked
/// against the rule of `kind` (io/names.hpp); soc::ConfigError naming the file otherwise.
std::vector<std::string> distinct_values(const CsvTable& table, std::string_view column, TextKind kind);

/// True when a gnuplot executable is on the PATH.
bool gnuplot_available();

/// Writes `script` to dir/<name>.gp and runs gnuplot in `dir` (a folder soc made:
/// a run's staging folder, or the private folder `soc plot` draws in). The script must
/// set its own terminals and outputs. Returns false (and prints a warning on
/// stderr) when gnuplot is missing or fails; figures are then absent.
bool run_gnuplot(const std::filesystem::path& dir, const std::string& name, const std::string& script);

/// The colour of series i in the figures with one line per agent (soc maze, soc compare):
/// ten distinct colours, repeating after ten.
inline const char* series_colour(std::size_t i) noexcept {
  static constexpr const char* kColours[] = {"#c0392b", "#2471a3", "#229954", "#8e44ad", "#d68910",
                                             "#17a589", "#5d6d7e", "#a04000", "#1b2631", "#f1948a"};
  return kColours[i % (sizeof kColours / sizeof kColours[0])];
}

/// The terminal settings soc's figures share, for an SVG and a PNG of one plot:
/// the script body is emitted twice, once per output.
std::string svg_and_png(const std::string& name, const std::string& body, int width = 900, int height = 540);

}  // namespace soc
