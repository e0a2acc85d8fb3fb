// A progress bar on stderr when it is a terminal; silent otherwise (piped, --quiet).
#pragma once
#include <chrono>
#include <string>

#include "common/base/interrupter.h"

namespace ocular {

class ProgressBar : public Interrupter {
 public:
  explicit ProgressBar(bool enabled);
  ~ProgressBar() override;
  void progress(double fraction, const std::string& stage) override;
  void finish();
  static bool stderr_is_terminal();

 private:
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace ocular
