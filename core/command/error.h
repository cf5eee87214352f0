#pragma once
// A command's bad option, in the words the CLI prints after "pronk <command>: ".
#include <stdexcept>

namespace pronk::command {

class CommandError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace pronk::command
