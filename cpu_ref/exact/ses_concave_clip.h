// Concave patches clipped by moving probes: the singular SES configurations of
// Contour-Buildup that have no closed form (ses_contour_buildup.h).
//
// A point x of the sphere of fixed probe q lies on the SES iff no accessible probe center
// is closer than p, i.e. iff its distance to the boundary of the accessible region A (the
// SAS) is >= p. That boundary is made of features whose distance to x is exact and cheap:
//  - vertices: the other fixed probes q_o (the caps of ses_area.h);
//  - arcs: the exposed arcs of the probe rings (the path of a probe rolling over two atoms):
//    the distance to the ring if the azimuth of x lies in the arc (else the nearest point of
//    the arc is an end, a vertex);
//  - faces: the exposed region of an SAS sphere (a probe rolling freely on one atom):
//    | |x - c_a| - R_a | if the radial projection of x onto SAS sphere a is exposed (else the
//    nearest point is on an arc or a vertex).
// The minimum over all features is the distance to the SAS, continuous in x (a 1-Lipschitz
// function), so the kept part of a concave polygon is {x : min distance >= p}: the union of
// the pieces removed by vertex caps, rolling probes and free probes, counted once, with
// nothing double counted where they overlap. A probe rolling over an arc that ends at q
// removes exactly the cap of the arc's far end (ses_area.cpp), so those arcs are not listed.
//
// The boundary of a clip is a sphere-torus curve (rolling probe) or a circle (free probe),
// in general not closed-form with the polygon. The clipped patch's area and moment are the
// closed form of the polygon minus the vertex caps (as for a regular patch) minus the part
// of it that the arcs and faces clip, integrated on the probe sphere in spherical
// coordinates about the polygon's centroid direction: over the azimuth by adaptive Simpson
// on the azimuths that the clip can reach (moving_support), along each meridian exactly
// (closed-form integrals of sin(theta) between the crossings, isolated with the Lipschitz
// bound -- the distance changes by at most p per radian -- and refined by regula falsi to
// 1e-14 rad). Tolerance: 1e-11 of the unit sphere's area per patch.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

#include "cpu_ref/exact/ses_contour_buildup.h"
#include "common/base/vec3.h"

namespace ocular {

// What the distance to the SAS near a fixed probe reads (all in one frame).
struct ConcaveClipView {
  const std::vector<Vec3d>& centers;
  const std::vector<double>& sas_radii;  // R = r + p
  const SesPatches& patches;
};

// A point is clipped when its distance to the listed features is below p (1 - this).
constexpr double kConcaveClipTolerance = 1e-10;

// The features listed for one concave patch (its overlapping fixed probes, clip_arcs,
// clip_faces), relative to its probe center q: positions of the size of the patch, so that
// the distance is a smooth function of the point however far the molecule lies from the
// origin (absolute coordinates of 1e5 A would add 1e-11 A of rounding noise per point).
class ConcaveClipFeatures {
 public:
  ConcaveClipFeatures() = default;
  ConcaveClipFeatures(const ConcaveClipView& v, const SesConcave& c);
  // Distance from q + x_rel to the nearest feature; HUGE_VAL where none applies.
  double distance(const Vec3d& x_rel) const { return std::min(vertex_distance(x_rel), moving_distance(x_rel)); }
  double vertex_distance(const Vec3d& x_rel) const;  // the other fixed probes only
  // The arcs and faces only; with a bound, HUGE_VAL unless some feature is nearer than it
  // (the exposure and azimuth tests are skipped for the features farther than the bound).
  double moving_distance(const Vec3d& x_rel, double bound = HUGE_VAL) const;
  // Caps of the unit sphere of q that contain every point the arcs and faces clip
  // (rigorous: the probe path is sampled and each sample's ball grown by the spacing).
  std::vector<std::pair<Vec3d, double>> moving_support() const;  // (axis, angular radius)
  bool clips(const Vec3d& x_rel) const {
    return vertex_distance(x_rel) < threshold_ || moving_distance(x_rel, threshold_) < threshold_;
  }
  double probe_A() const { return p_; }

 private:
  friend void find_concave_clips(const ConcaveClipView&, const std::vector<uint32_t>&, const std::vector<uint32_t>&,
                                 SesConcave&);
  struct Arc {
    Vec3d center, axis, e1, e2;
    double rho = 0, t1 = 0, t2 = 0;
    Vec3d u1, u2;  // the directions of the arc's ends (e1 cos t + e2 sin t), for the azimuth test
  };
  struct Face {
    Vec3d center;
    double R = 0;
    uint32_t cut_begin = 0, cut_end = 0;  // into cutting_
  };
  void add_arc(const ConcaveClipView& v, const Vec3d& q, uint32_t saddle, uint32_t arc);
  void add_face(const ConcaveClipView& v, const Vec3d& q, uint32_t atom);
  double arc_distance(const Arc& a, const Vec3d& x, double bound = HUGE_VAL) const;
  double face_distance(const Face& f, const Vec3d& x, double bound = HUGE_VAL) const;
  std::vector<Vec3d> vertices_;
  std::vector<Arc> arcs_;
  std::vector<Face> faces_;
  std::vector<std::pair<Vec3d, double>> cutting_;  // (center - q, R^2) of the balls that cut a face
  double p_ = 0, threshold_ = 0;
};

// Caps of the unit sphere of q: the balls of the overlapping fixed probes (axis toward the
// other probe, cosine d / 2p); with the hemispheres beyond the polygon's edges, the caps
// whose complement is the patch's closed-form region (polygon minus vertex caps).
std::vector<SphereCap> concave_vertex_caps(const ConcaveClipView& v, const SesConcave& c);
std::vector<SphereCap> concave_region_caps(const ConcaveClipView& v, const SesConcave& c);

struct ConcaveIntegral {
  double unit_area = 0;  // area of the kept region on the unit sphere
  Vec3d unit_moment;     // integral of u dA over it (u the unit direction from q)
  size_t evaluations = 0;  // distance evaluations spent
};
// The kept region of patch c (polygon of its contact directions minus everything within p
// of the listed features), numerically as described above. Throws InputError naming the
// atoms if the integration does not converge within its budget (never seen).
ConcaveIntegral clipped_concave_integral(const ConcaveClipView& v, const SesConcave& c);

// Whether the patch of a probe touching three atoms is unclipped within the system of those
// three atoms alone, which proves it unclipped in the molecule (every other SAS point lies
// outside their SAS balls, so no nearer to the polygon than their union's boundary): the
// other meeting point q' of the three SAS spheres no nearer than p (or one of the fixed
// probes whose caps the patch loses), the polygon inside the wedge each third ball covers
// about each pair's ring (exactly: then the rolling probe is nearest at q or q'), and at the
// detection's polygon grid, every point inside the three balls with its projection onto an
// own SAS sphere within p covered by the other two. Most patches pass (82-85 % of 1AF6's and
// of AdK's with hydrogens); the rest go through the molecule's features (find_concave_clips).
bool concave_unclipped_by_own_atoms(const ConcaveClipView& v, const SesConcave& c);

// Whether a probe on the ring arc psi in [lo, hi] (center ring_center relative to q, frame
// e1, e2, radius rho) can come within p (1 - 1e-9) of the spherical polygon of q (its unit
// corner directions, counterclockwise seen from outside; vertex caps ignored, so never less
// than the patch itself): false only where proven, by the distance's Lipschitz bound on
// spans halved up to 24 times; true where a sample comes that close or the proof fails.
bool ring_window_may_reach_polygon(const Vec3d& ring_center, const Vec3d& e1, const Vec3d& e2, double rho, double lo,
                                   double hi, const std::vector<Vec3d>& corners, double p);

// Decides whether patch c is clipped and, if so, fills c.clip_arcs and c.clip_faces with
// every arc and face that may come within p of it (so that the distance is exact there).
// For the patches concave_unclipped_by_own_atoms does not prove unclipped (the Contour-
// Buildup asks it first, before it gathers the features near q).
// Given: the saddles of the atoms whose SAS spheres pass within 2 p of q (`near_saddles`,
// indices into saddles) and those atoms (`near_atoms`). Every point within p of the polygon
// lies in a ball B(mc, rc) about the polygon's mean direction (rc <= 2 p): the candidate
// arcs are the parts of arcs (except those ending at q) inside it, each dropped when
// ring_window_may_reach_polygon proves it cannot reach the polygon; the candidate faces
// those whose sphere meets that ball near the polygon (the polygon's nearest point within
// R + p of the center), bounded by a candidate arc or with the ball's projection exposed.
// Detection, for each kept arc: the clip cap {x : |x - y| < p} of probe positions y sampled
// along its window (9 per window), tested exactly against the polygon and conservatively
// against the vertex caps (inside one cap = covered); for each kept arc and candidate face,
// and the faces of the touching atoms: a barycentric grid of 42 points per fan triangle of
// the polygon outside the vertex caps. An arc is thus tested rigorously (vertex caps
// aside); a face's intrusion narrower than the grid is missed (its area is then below the
// grid spacing's square). Lists stay empty for a regular patch.
void find_concave_clips(const ConcaveClipView& v, const std::vector<uint32_t>& near_saddles,
                        const std::vector<uint32_t>& near_atoms, SesConcave& c);

}  // namespace ocular
