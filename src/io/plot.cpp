#include "soc/io/plot.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <fstream>

#include <fmt/format.h>

namespace soc {

namespace {
// Runs `gnuplot <script>` in `dir` with its output to `log`, without a shell
// (folder and file names are passed as they are). Returns gnuplot's exit code,
// or -1 when it could not be started.
int spawn_gnuplot(const std::filesystem::path& dir, const std::string& script, const std::string& log) {
  const pid_t pid = ::fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    // The command line blocks its termination signals for its signal thread
    // (io/output_dir.hpp); gnuplot gets the default ones back.
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    if (::chdir(dir.c_str()) != 0) ::_exit(126);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, STDOUT_FILENO);
      ::dup2(fd, STDERR_FILENO);
      ::close(fd);
    }
    ::execlp("gnuplot", "gnuplot", script.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
}  // namespace

bool gnuplot_available() {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return false;
  std::string p(path);
  std::size_t from = 0;
  while (from <= p.size()) {
    const std::size_t to = std::min(p.find(':', from), p.size());
    const std::filesystem::path candidate = std::filesystem::path(p.substr(from, to - from)) / "gnuplot";
    if (::access(candidate.c_str(), X_OK) == 0) return true;
    from = to + 1;
  }
  return false;
}

std::string gnuplot_quote(std::string_view text) {
  std::string out = "'";
  for (char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      out += ' ';
      continue;
    }
    if (c == '\'') out += '\'';  // a quote inside single quotes is doubled
    out += c;
  }
  return out + "'";
}

std::vector<std::string> distinct_values(const CsvTable& table, std::string_view column, TextKind kind) {
  const std::size_t c = table.column(column);
  std::vector<std::string> out;
  for (const auto& row : table.rows) {
    if (std::find(out.begin(), out.end(), row[c]) != out.end()) continue;
    require_text(table.source, fmt::format("column {}:", column), row[c], kind);
    out.push_back(row[c]);
  }
  return out;
}

bool run_gnuplot(const std::filesystem::path& dir, const std::string& name, const std::string& script) {
  const std::filesystem::path file = dir / (name + ".gp");
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out << script;
  }
  if (!gnuplot_available()) {
    fmt::print(stderr, "warning: gnuplot is not installed; {} was not drawn (its script is kept)\n", name);
    return false;
  }
  const int rc = spawn_gnuplot(dir, name + ".gp", name + ".log");
  std::error_code ec;
  if (rc != 0) {
    fmt::print(stderr, "warning: gnuplot failed on {}.gp (exit {}); its messages are in {}.log\n", name, rc, name);
    return false;
  }
  std::filesystem::remove(dir / (name + ".log"), ec);
  return true;
}

std::string svg_and_png(const std::string& name, const std::string& body, int width, int height) {
  // The body is written out once per terminal (not `replot`, which would redraw only
  // the last panel of a multiplot).
  return fmt::format(
      "# Drawn by soc; edit and run `gnuplot {0}.gp` in this folder to restyle.\n"
      "set terminal svg size {2},{3} dynamic enhanced font 'DejaVu Sans,12' background rgb 'white'\n"
      "set output {4}\n"
      "{1}\n"
      "unset output\n"
      "reset\n"
      "set terminal pngcairo size {2},{3} enhanced font 'DejaVu Sans,10' background rgb 'white'\n"
      "set output {5}\n"
      "{1}\n"
      "unset output\n",
      name, body, width, height, gnuplot_quote(name + ".svg"), gnuplot_quote(name + ".png"));
}

}  // namespace soc
