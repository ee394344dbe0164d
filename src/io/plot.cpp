#include "soc/io/plot.hpp"

#include <cstdlib>
#include <fstream>

#include <fmt/format.h>

namespace soc {

bool gnuplot_available() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

bool run_gnuplot(const std::filesystem::path& dir, const std::string& name, const std::string& script) {
  const std::filesystem::path file = dir / (name + ".gp");
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out << script;
  }
  if (!gnuplot_available()) {
    fmt::print(stderr, "warning: gnuplot is not installed; {} was not drawn (its script is {})\n", name,
               file.string());
    return false;
  }
  const std::string cmd =
      fmt::format("cd '{}' && gnuplot '{}.gp' > '{}.log' 2>&1", dir.string(), name, name);
  const int rc = std::system(cmd.c_str());
  std::error_code ec;
  if (rc != 0) {
    fmt::print(stderr, "warning: gnuplot failed on {}; see {}.log\n", file.string(), (dir / name).string());
    return false;
  }
  std::filesystem::remove(dir / (name + ".log"), ec);
  return true;
}

std::string svg_and_png(const std::string& name, const std::string& body, int width, int height) {
  return fmt::format(
      "# Drawn by soc; edit and run `gnuplot {0}.gp` in this folder to restyle.\n"
      "set terminal svg size {2},{3} dynamic enhanced font 'DejaVu Sans,12' background rgb 'white'\n"
      "set output '{0}.svg'\n"
      "{1}\n"
      "set terminal pngcairo size {2},{3} enhanced font 'DejaVu Sans,10' background rgb 'white'\n"
      "set output '{0}.png'\n"
      "replot\n"
      "unset output\n",
      name, body, width, height);
}

}  // namespace soc
