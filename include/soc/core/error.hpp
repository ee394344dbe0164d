#pragma once
// Errors in what the user gave soc (a configuration, a --set, a maze file): the
// message names the place (file:line or --set) and the problem. The command
// line turns them into exit code 2.
#include <stdexcept>
#include <string>

namespace soc {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace soc
