// Bad user input: scenario files, CLI arguments, model files, inputs read by common/io.h. A header
// of its own so that readers and parsers at any layer throw it without the YAML layer
// (docs/architecture.md "Input and output").
#pragma once

#include <stdexcept>

namespace hrisim {

// The message is complete: it names the file (file:line:col when known) and the bad value.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hrisim
