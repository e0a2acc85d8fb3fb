// LDR-FLIP image difference evaluator (Andersson, Nilsson, Akenine-Moeller, Oskarsson,
// Astrom, Fairchild, "FLIP: A Difference Evaluator for Alternating Images", HPG 2020).
// Independent implementation from the paper's description.
#pragma once

#include <vector>

#include "common/render/frame.h"

namespace ocular::validate {

struct FlipResult {
  std::vector<float> error_map;  // width*height values in [0,1], row-major
  double mean = 0;               // mean of error_map over all pixels
  int width = 0, height = 0;
};

// a, b: linear RGB, 3 floats per pixel, row-major, same size (width*height*3 each).
// They are clamped to [0,1] and encoded to sRGB internally, because the paper's LDR-FLIP
// takes sRGB inputs in [0,1]. ppd: pixels per degree of visual angle (the paper's default
// 67.02 for a 0.7 m viewing distance and a 3840-px-wide, 0.7 m wide monitor).
// The result is symmetric in (a, b): both pipelines use only |differences|.
// Throws InputError on bad sizes or a non-positive / non-finite ppd.
FlipResult compute_flip(const std::vector<float>& a_linear_rgb, const std::vector<float>& b_linear_rgb,
                        int width, int height, double ppd = 67.02);

// The same on the color planes of two frames of one size.
FlipResult compute_flip(const Frame& a, const Frame& b, double ppd = 67.02);

}  // namespace ocular::validate
