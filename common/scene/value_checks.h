// The accepted range of the user-facing values that more than one input carries (scene
// JSON keys and command-line flags): one rule and one message each, checked where the
// value enters. Each input reports the message behind its own location
// ("scene.json: $.representations[0].probe_radius_A: ...", "--probe: ...").
// Algorithms keep their own documented preconditions for programmatic callers.
#pragma once
#include <optional>
#include <string>

namespace ocular {

constexpr double kMaxProbeRadiusA = 100.0;

// nullopt when `probe_A` is a probe radius Ocular accepts (finite, 0 <= r <= 100 A), else
// what is wrong with it ("must be between 0 and 100 A, got -1.4").
std::optional<std::string> probe_radius_problem(double probe_A);

// Throws InputError("<where>: <problem>") for a probe radius outside the range.
void check_probe_radius_A(double probe_A, const std::string& where);

}  // namespace ocular
