// Progress reporting and cancellation for long operations (the OpenVDB "interrupter"
// idea): libraries call progress() now and then and stop with Cancelled when asked.
#pragma once
#include <string>

namespace ocular {

class Interrupter {
 public:
  virtual ~Interrupter() = default;
  // fraction in [0, 1] of `stage`; may be called from any thread, but not concurrently.
  virtual void progress(double /*fraction*/, const std::string& /*stage*/) {}
  virtual bool cancelled() const { return false; }
};

}  // namespace ocular
