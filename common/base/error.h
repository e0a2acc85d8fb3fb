// Typed exceptions thrown by the libraries. Only main() turns them into a one-line
// message and an exit code; a library never calls exit().
#pragma once
#include <stdexcept>
#include <string>

namespace ocular {

// Bad user input: a file, a scene key, a command-line value. what() is the whole
// one-line message, already naming the file (and line or JSON path) where known.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& msg) : std::runtime_error(msg) {}
  // "file:line: message"
  InputError(const std::string& file, int line, const std::string& msg)
      : std::runtime_error(file + ":" + std::to_string(line) + ": " + msg) {}
};

// A device or library failure that is not the user's input (Embree, OpenCL, EGL, I/O).
class DeviceError : public std::runtime_error {
 public:
  explicit DeviceError(const std::string& msg) : std::runtime_error(msg) {}
};

// An operation cancelled through an Interrupter.
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("cancelled") {}
};

}  // namespace ocular
