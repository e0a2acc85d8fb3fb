// The result of an expensive build kept beside the exact input it was built from, so that a
// frame whose input equals the last one's reuses the result: a representation's surface
// (SES patches, a Gaussian mesh, an AO volume) is recomputed only when the coordinates,
// radii, colors or parameters it depends on changed — over a trajectory where part of the
// system does not move, a turntable, or a static scene rendered twice.
//
// Equality is exact (the input's operator==, field by field), not a hash: a reused result
// is the one a rebuild would give, bit for bit. The copy of the input costs its size
// (e.g. 56 bytes an atom), small beside what it saves.
#pragma once
#include <optional>
#include <utility>

namespace ocular {

template <class Input, class Result>
class LastBuilt {
 public:
  // The result for `input`: the kept one when `input` equals the kept input, else
  // build() (whose result is kept with a copy of `input`). *reused says which. A build
  // that throws leaves nothing kept.
  template <class Build>
  const Result& get(const Input& input, Build&& build, bool* reused = nullptr) {
    if (result_ && *input_ == input) {
      if (reused) *reused = true;
      return *result_;
    }
    clear();
    Result r = build();
    input_.emplace(input);
    result_.emplace(std::move(r));
    if (reused) *reused = false;
    return *result_;
  }
  void clear() {
    result_.reset();
    input_.reset();
  }
  bool empty() const { return !result_; }

 private:
  std::optional<Input> input_;
  std::optional<Result> result_;
};

}  // namespace ocular
