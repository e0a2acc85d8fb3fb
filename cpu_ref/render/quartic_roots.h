// Real roots of polynomials of degree <= 4 in double precision, for the reference
// backend's ray-torus intersection (cpu_ref/render/ses_patch_geometry.h).
//
// Two solvers, compared in tests/ref/quartic_roots_test.cpp:
//  - polynomial_roots_in(): root isolation. The roots of the derivative (recursively,
//    down to a stable quadratic) split [lo, hi] into pieces on which p is monotone; each
//    piece with a sign change holds exactly one root, found by Newton's method safeguarded
//    by bisection to full double precision. It never misses a root where p changes sign
//    and never reports a root outside [lo, hi]; it misses only roots of even multiplicity
//    (a ray exactly tangent to the surface, where p touches 0 without crossing). Cost:
//    a few dozen polynomial evaluations.
//  - ferrari_quartic_roots(): the closed form (Ferrari's method: depressed quartic,
//    resolvent cubic by Cardano / trigonometric form, two quadratics), optionally
//    polished by Newton steps. Fast, but its error grows with the spread of the roots'
//    magnitudes and near multiple roots of the resolvent: in double on rays grazing spindle
//    tori it loses or invents roots (the test counts how often).
// The reference uses polynomial_roots_in(): it is the one whose failure modes are
// provably confined to exact tangency.
#pragma once

namespace ocular {

// c[0] + c[1] t + ... + c[degree] t^degree; degree 0..4 (c[degree] may be 0: lower degree).
// Writes the real roots in [lo, hi] to roots in increasing order; returns their count.
int polynomial_roots_in(const double* c, int degree, double lo, double hi, double roots[4]);

// All real roots of c[0] + ... + c[4] t^4 (c[4] != 0) by Ferrari's method, increasing;
// `newton_steps` Newton iterations polish each root. Returns the count.
int ferrari_quartic_roots(const double c[5], double roots[4], int newton_steps = 0);

}  // namespace ocular
