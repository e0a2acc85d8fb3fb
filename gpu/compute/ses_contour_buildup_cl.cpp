#include "gpu/compute/ses_contour_buildup_cl.h"
#include "common/base/timer.h"
#include "common/base/math.h"

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <string>
#include <map>
#include <utility>

#include "common/base/error.h"
#include "gpu/compute/cl_program.h"
#include "gpu/compute/exclusive_scan.h"

namespace ocular::rt {

namespace {



constexpr uint32_t kInitialMaxNeighbors = 96;
constexpr uint32_t kHardMaxNeighbors = 1024;
constexpr int kMaxPointsTries[] = {64, 256};
constexpr int kSmallList = 128;       // caps list of the kernels for up to 128 neighbors
constexpr float kCoincidentA = 1e-4f;  // atoms closer than this are one position

cl::Buffer make_buffer(const cl::Context& c, size_t bytes) {
  return cl::Buffer(c, CL_MEM_READ_WRITE, std::max<size_t>(bytes, 16));
}

void launch(cl::CommandQueue& q, const cl::Kernel& k, size_t n) {
  if (n == 0) return;
  q.enqueueNDRangeKernel(k, cl::NullRange, cl::NDRange(round_up(n, 64)), cl::NDRange(64));
}

// The host's part: local coordinates (double subtraction, then float), the atoms' device
// records and the uniform grid of their centers (counting sort by cell).
struct HostGrid {
  std::vector<cl_float4> atoms, colors;  // xyz local center, w SAS radius; rgb albedo
  std::vector<cl_float> radii;           // van der Waals radii
  std::vector<cl_int> ids;               // global atom ids
  std::vector<cl_uint> cell_start, cell_atoms;
  cl_float4 origin_inv_cell;             // xyz grid origin, w 1 / cell edge
  cl_int4 dims;                          // cells per axis
  double max_sas_radius_A = 0;           // largest R (as float)
  double cell_A = 0;                     // cell edge
};

HostGrid host_grid(const SesSurfacePrim& surf, const Vec3d& origin) {
  const size_t n = surf.atoms.size();
  HostGrid g;
  std::vector<cl_float4>& atoms = g.atoms;
  std::vector<cl_float4>& colors = g.colors;
  atoms.resize(n);
  colors.resize(n);
  g.radii.resize(n);
  g.ids.resize(n);
  double Rmax = 0;
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (size_t i = 0; i < n; ++i) {
    const SesAtom& a = surf.atoms[i];
    const Vec3d r = a.center - origin;
    const double R = a.radius_A + surf.probe_A;
    atoms[i].s[0] = float(r.x), atoms[i].s[1] = float(r.y), atoms[i].s[2] = float(r.z), atoms[i].s[3] = float(R);
    colors[i].s[0] = a.color.r, colors[i].s[1] = a.color.g, colors[i].s[2] = a.color.b, colors[i].s[3] = 0;
    g.radii[i] = float(a.radius_A);
    g.ids[i] = a.atom_id;
    Rmax = std::max(Rmax, double(atoms[i].s[3]));
    for (int ax = 0; ax < 3; ++ax) {
      lo[ax] = std::min(lo[ax], double(atoms[i].s[ax]));
      hi[ax] = std::max(hi[ax], double(atoms[i].s[ax]));
    }
  }
  // Cell edge >= the largest R_k + R_j, so every neighbor lies in the 27 cells around.
  double cell = std::max(2 * Rmax * (1 + 1e-6), 1e-3);
  int cd[3];
  for (;;) {
    size_t cells = 1;
    for (int ax = 0; ax < 3; ++ax) {
      cd[ax] = int(std::floor((hi[ax] - lo[ax]) / cell)) + 1;
      cells *= size_t(cd[ax]);
    }
    if (cells <= std::max<size_t>(4 * n, 1 << 16)) break;
    cell *= 1.25;
  }
  const size_t ncells = size_t(cd[0]) * cd[1] * cd[2];
  std::vector<cl_uint>& cell_start = g.cell_start;
  std::vector<cl_uint>& cell_atoms = g.cell_atoms;
  cell_start.assign(ncells + 1, 0);
  cell_atoms.resize(n);
  std::vector<cl_uint> cell_of(n);
  for (size_t i = 0; i < n; ++i) {
    size_t c[3];
    for (int ax = 0; ax < 3; ++ax)
      c[ax] = size_t(std::clamp(int(std::floor((double(atoms[i].s[ax]) - lo[ax]) / cell)), 0, cd[ax] - 1));
    cell_of[i] = cl_uint(c[0] + cd[0] * (c[1] + cd[1] * c[2]));
    ++cell_start[cell_of[i] + 1];
  }
  for (size_t c = 0; c < ncells; ++c) cell_start[c + 1] += cell_start[c];
  {
    std::vector<cl_uint> fill(cell_start.begin(), cell_start.end() - 1);
    for (size_t i = 0; i < n; ++i) cell_atoms[fill[cell_of[i]]++] = cl_uint(i);
  }
  // The kernel recomputes the cell from floats: make its origin and 1/cell the same
  // floats, with cells a hair larger than needed so rounding cannot lose a neighbor.
  cl_float4& gorg = g.origin_inv_cell;
  gorg.s[0] = float(lo[0]), gorg.s[1] = float(lo[1]), gorg.s[2] = float(lo[2]), gorg.s[3] = float(1.0 / cell);
  g.max_sas_radius_A = Rmax;
  g.cell_A = cell;
  cl_int4& cdims = g.dims;
  cdims.s[0] = cd[0], cdims.s[1] = cd[1], cdims.s[2] = cd[2], cdims.s[3] = 0;
  return g;
}

}  // namespace

struct SesContourBuildupCl::Impl {
  const ClContext& cl;
  ExclusiveScan scan;
  struct Kernels {
    cl::Kernel neighbors, arc_count, arc_write, atom_status, atoms_write, overlap_count, overlap_write;
  };
  // By (max crossing points per circle, max caps reaching one circle): private array sizes.
  std::map<std::pair<int, int>, Kernels> kernels;

  explicit Impl(const ClContext& c) : cl(c), scan(c) { get(kMaxPointsTries[0], kSmallList); }

  // Device buffers kept between builds (grown by half when too small): a rebuild of a
  // similar surface allocates nothing.
  struct Buf {
    cl::Buffer b;
    size_t cap = 0;
  };
  std::map<std::string, Buf> bufs;
  cl::Buffer buf(const std::string& name, size_t bytes) {
    Buf& e = bufs[name];
    bytes = std::max<size_t>(bytes, 16);
    if (bytes > e.cap) {
      const size_t c = round_up(std::max(bytes, e.cap + e.cap / 2), 64);
      e.b = cl::Buffer();  // release the old one first
      e.b = make_buffer(cl.context(), c);
      e.cap = c;
    }
    return e.b;
  }

  Kernels& get(int max_points, int max_list) {
    const auto key = std::make_pair(max_points, max_list);
    auto it = kernels.find(key);
    if (it != kernels.end()) return it->second;
    cl::Program p = build_program(cl, "ses_contour_buildup.cl",
                                  "-DOCULAR_SES_MAX_POINTS=" + std::to_string(max_points) +
                                      " -DOCULAR_SES_MAX_LIST=" + std::to_string(max_list));
    Kernels k;
    k.neighbors = make_kernel(p, "ses_neighbors");
    k.arc_count = make_kernel(p, "ses_arc_count");
    k.arc_write = make_kernel(p, "ses_arc_write");
    k.atom_status = make_kernel(p, "ses_atom_status");
    k.atoms_write = make_kernel(p, "ses_atoms_write");
    k.overlap_count = make_kernel(p, "ses_overlap_count");
    k.overlap_write = make_kernel(p, "ses_overlap_write");
    return kernels.emplace(key, k).first->second;
  }

  SesPatchBuffers run(const SesSurfacePrim& surf, const Vec3d& origin, SesBuildStats& st, int max_points,
                      int& overflow_atom);
};

SesContourBuildupCl::SesContourBuildupCl(const ClContext& cl) : impl_(std::make_unique<Impl>(cl)) {}
SesContourBuildupCl::~SesContourBuildupCl() = default;

SesPatchBuffers SesContourBuildupCl::build(const SesSurfacePrim& surf, const Vec3d& local_origin,
                                           SesBuildStats* stats) {
  const double p = surf.probe_A;
  if (!(p >= 0) || !std::isfinite(p)) throw InputError("SES: the probe radius must be a finite number >= 0");
  if (!is_finite(local_origin)) throw InputError("SES: the local origin is not finite");
  for (size_t i = 0; i < surf.atoms.size(); ++i) {
    const SesAtom& a = surf.atoms[i];
    if (!is_finite(a.center) || !(a.radius_A > 0) || !std::isfinite(a.radius_A))
      throw InputError("SES: atom " + std::to_string(a.atom_id) +
                       " has a non-finite position or a radius that is not a positive number");
  }
  if (surf.atoms.size() >= (size_t(1) << 31) / kHardMaxNeighbors)
    throw InputError("SES: too many atoms for the real-time Contour-Buildup (" + std::to_string(surf.atoms.size()) +
                     ")");
  const auto t0 = Clock::now();
  SesBuildStats st;
  SesPatchBuffers out;
  for (int mp : kMaxPointsTries) {
    int overflow_atom = -1;
    st = SesBuildStats{};
    out = impl_->run(surf, local_origin, st, mp, overflow_atom);
    if (overflow_atom < 0) break;
    if (mp == kMaxPointsTries[std::size(kMaxPointsTries) - 1])
      throw InputError("SES: atom " + std::to_string(surf.atoms[size_t(overflow_atom)].atom_id) + " has more than " +
                       std::to_string(mp) + " exposed crossing points on one circle (degenerate input)");
  }
  st.total_s = seconds_since(t0);
  if (stats) *stats = st;
  return out;
}

SesPatchBuffers SesContourBuildupCl::Impl::run(const SesSurfacePrim& surf, const Vec3d& origin, SesBuildStats& st,
                                               int max_points, int& overflow_atom) {
  SesPatchBuffers out;
  out.probe_A = surf.probe_A;
  const size_t n = surf.atoms.size();
  if (n == 0) return out;
  const float probe = float(surf.probe_A);

  // Host: local coordinates and the uniform grid.
  auto tg = Clock::now();
  HostGrid hg = host_grid(surf, origin);
  const std::vector<cl_float4>& atoms = hg.atoms;
  const std::vector<cl_float4>& colors = hg.colors;
  const std::vector<cl_float>& radii = hg.radii;
  const std::vector<cl_int>& ids = hg.ids;
  const std::vector<cl_uint>& cell_start = hg.cell_start;
  const std::vector<cl_uint>& cell_atoms = hg.cell_atoms;
  const cl_float4 gorg = hg.origin_inv_cell;
  const cl_int4 cdims = hg.dims;

  cl::CommandQueue& q = cl.queue();
  const char* step = "uploading atoms";
  try {
    Kernels& K0 = get(max_points, kSmallList);
    cl::Buffer b_atoms = buf("b_atoms", n * sizeof(cl_float4));
    cl::Buffer b_colors = buf("b_colors", n * sizeof(cl_float4));
    cl::Buffer b_radii = buf("b_radii", n * sizeof(cl_float));
    cl::Buffer b_ids = buf("b_ids", n * sizeof(cl_int));
    cl::Buffer b_cell_start = buf("b_cell_start", cell_start.size() * sizeof(cl_uint));
    cl::Buffer b_cell_atoms = buf("b_cell_atoms", n * sizeof(cl_uint));
    q.enqueueWriteBuffer(b_atoms, CL_FALSE, 0, n * sizeof(cl_float4), atoms.data());
    q.enqueueWriteBuffer(b_colors, CL_FALSE, 0, n * sizeof(cl_float4), colors.data());
    q.enqueueWriteBuffer(b_radii, CL_FALSE, 0, n * sizeof(cl_float), radii.data());
    q.enqueueWriteBuffer(b_ids, CL_FALSE, 0, n * sizeof(cl_int), ids.data());
    q.enqueueWriteBuffer(b_cell_start, CL_FALSE, 0, cell_start.size() * sizeof(cl_uint), cell_start.data());
    q.enqueueWriteBuffer(b_cell_atoms, CL_FALSE, 0, n * sizeof(cl_uint), cell_atoms.data());
    q.finish();
    st.grid_s = seconds_since(tg);

    // Neighbor lists; rerun with a larger slot count when an atom has more neighbors.
    step = "finding neighbors";
    auto tn = Clock::now();
    cl_uint maxn = kInitialMaxNeighbors;
    cl::Buffer b_nbr_idx, b_nbr_cap, b_nbr_count = buf("b_nbr_count", n * sizeof(cl_uint)),
                                     b_flags = buf("b_flags", n * sizeof(cl_int)), b_dup;
    std::vector<cl_uint> counts(n);
    for (;;) {
      b_nbr_idx = buf("b_nbr_idx", n * maxn * sizeof(cl_int));
      b_nbr_cap = buf("b_nbr_cap", n * maxn * sizeof(cl_float4));
      b_dup = buf("b_dup", n * maxn);
      set_args(K0.neighbors, b_atoms, b_cell_atoms, b_cell_start, cdims, gorg, cl_float(kCoincidentA), cl_uint(n), maxn,
               b_nbr_idx, b_nbr_cap, b_nbr_count, b_flags, b_dup);
      launch(q, K0.neighbors, n);
      q.enqueueReadBuffer(b_nbr_count, CL_TRUE, 0, n * sizeof(cl_uint), counts.data());
      const auto mx = std::max_element(counts.begin(), counts.end());
      st.max_neighbors = *mx;
      if (*mx <= maxn) break;
      if (*mx > kHardMaxNeighbors)
        throw InputError("SES: atom " + std::to_string(surf.atoms[size_t(mx - counts.begin())].atom_id) + " has " +
                         std::to_string(*mx) + " neighbors (more than " + std::to_string(kHardMaxNeighbors) +
                         ": degenerate input)");
      maxn = cl_uint(round_up(*mx, 32));
    }
    st.neighbors_s = seconds_since(tn);
    // Every neighbor of an atom may reach one of its circles: size the caps list for maxn
    // (the second try, after too many crossing points, takes the largest).
    Kernels& K = get(max_points, max_points > kMaxPointsTries[0] || maxn > cl_uint(kSmallList)
                                     ? int(kHardMaxNeighbors)
                                     : kSmallList);

    // Exposed arcs of every circle: counts.
    step = "finding exposed arcs";
    auto ta = Clock::now();
    const size_t items = n * maxn;
    cl::Buffer b_tcount = buf("b_tcount", items * sizeof(cl_uint)), b_pcount = buf("b_pcount", items * sizeof(cl_uint)),
               b_acount = buf("b_acount", items * sizeof(cl_uint));
    cl::Buffer b_toff = buf("b_toff", items * sizeof(cl_uint)), b_poff = buf("b_poff", items * sizeof(cl_uint));
    cl::Buffer b_err = buf("b_err", sizeof(cl_int));
    const cl_int err_init = INT_MAX;
    q.enqueueWriteBuffer(b_err, CL_FALSE, 0, sizeof(cl_int), &err_init);
    {
      set_args(K.arc_count, b_atoms, b_nbr_idx, b_nbr_cap, b_nbr_count, b_flags, b_dup, maxn, cl_uint(items),
               cl_float(probe), b_err, b_tcount, b_pcount, b_acount);
      launch(q, K.arc_count, items);
    }
    cl_int err_atom = INT_MAX;
    q.enqueueReadBuffer(b_err, CL_TRUE, 0, sizeof(cl_int), &err_atom);
    st.arcs_s = seconds_since(ta);
    if (err_atom != INT_MAX) {
      overflow_atom = err_atom;
      return out;
    }

    // Prefix sums and writes.
    step = "compacting patches";
    auto tc = Clock::now();
    q.enqueueCopyBuffer(b_tcount, b_toff, 0, 0, items * sizeof(cl_uint));
    q.enqueueCopyBuffer(b_pcount, b_poff, 0, 0, items * sizeof(cl_uint));
    const uint32_t ntori = scan.run(b_toff, items);
    const uint32_t nprobes = scan.run(b_poff, items);
    cl::Buffer b_tori = buf("b_tori", size_t(ntori) * sizeof(SesTorusGpu));
    cl::Buffer b_probes = buf("b_probes", size_t(nprobes) * sizeof(SesProbeGpu));
    if (ntori + nprobes > 0) {
      int a = 0;
      a = set_args_at(K.arc_write, a, b_atoms, b_nbr_idx, b_nbr_cap, b_nbr_count, b_flags, b_dup, maxn, cl_uint(items),
                      cl_float(probe), b_err, b_toff, b_poff, b_tcount, b_pcount, b_tori, b_probes);
      launch(q, K.arc_write, items);
    }
    cl::Buffer b_capc = buf("b_capc", n * sizeof(cl_uint)), b_capoff = buf("b_capoff", n * sizeof(cl_uint));
    {
      set_args(K.atom_status, b_nbr_count, b_flags, b_acount, maxn, cl_uint(n), b_capc);
      launch(q, K.atom_status, n);
    }
    q.enqueueCopyBuffer(b_capc, b_capoff, 0, 0, n * sizeof(cl_uint));
    const uint32_t ncaps = scan.run(b_capoff, n);
    cl::Buffer b_out_atoms = buf("b_out_atoms", n * sizeof(SesAtomGpu));
    cl::Buffer b_out_caps = buf("b_out_caps", size_t(ncaps) * sizeof(SesCapGpu));
    {
      set_args(K.atoms_write, b_atoms, b_radii, b_colors, b_ids, b_flags, b_capc, b_capoff, b_nbr_cap, maxn, cl_uint(n),
               b_out_atoms, b_out_caps);
      launch(q, K.atoms_write, n);
    }
    q.finish();
    st.compact_s = seconds_since(tc);

    // Probe-probe overlaps: count, scan, write.
    step = "finding probe overlaps";
    auto to = Clock::now();
    uint32_t noverlaps = 0;
    cl::Buffer b_ov = buf("b_ov", 16);
    if (nprobes > 0 && probe > 0) {
      const int reach = int(std::ceil((hg.max_sas_radius_A + 2.0 * double(probe)) / hg.cell_A * (1 + 1e-6)));
      cl::Buffer b_ocount = buf("b_ocount", size_t(nprobes) * sizeof(cl_uint));
      cl::Buffer b_ooff = buf("b_ooff", size_t(nprobes) * sizeof(cl_uint));
      auto set_common = [&](cl::Kernel& k) {
        int a = 0;
        a = set_args_at(k, a, b_atoms, b_cell_atoms, b_cell_start, cdims, gorg, cl_int(reach), cl_uint(n), maxn, b_poff,
                        cl_uint(nprobes), cl_float(probe), b_probes);
        return a;
      };
      int a = set_common(K.overlap_count);
      K.overlap_count.setArg(a++, b_ocount);
      launch(q, K.overlap_count, nprobes);
      q.enqueueCopyBuffer(b_ocount, b_ooff, 0, 0, size_t(nprobes) * sizeof(cl_uint));
      noverlaps = scan.run(b_ooff, nprobes);
      b_ov = buf("b_ov", size_t(noverlaps) * 4 * sizeof(cl_float));
      a = set_common(K.overlap_write);
      K.overlap_write.setArg(a++, b_ooff);
      K.overlap_write.setArg(a++, b_ov);
      launch(q, K.overlap_write, nprobes);
      q.finish();
    }
    st.overlaps_s = seconds_since(to);

    step = "reading back";
    auto tr = Clock::now();
    out.probe_overlaps.resize(size_t(noverlaps) * 4);
    if (noverlaps)
      q.enqueueReadBuffer(b_ov, CL_FALSE, 0, size_t(noverlaps) * 4 * sizeof(cl_float), out.probe_overlaps.data());
    out.atoms.resize(n);
    out.caps.resize(ncaps);
    out.tori.resize(ntori);
    out.probes.resize(nprobes);
    q.enqueueReadBuffer(b_out_atoms, CL_FALSE, 0, n * sizeof(SesAtomGpu), out.atoms.data());
    if (ncaps) q.enqueueReadBuffer(b_out_caps, CL_FALSE, 0, size_t(ncaps) * sizeof(SesCapGpu), out.caps.data());
    if (ntori) q.enqueueReadBuffer(b_tori, CL_FALSE, 0, size_t(ntori) * sizeof(SesTorusGpu), out.tori.data());
    if (nprobes) q.enqueueReadBuffer(b_probes, CL_FALSE, 0, size_t(nprobes) * sizeof(SesProbeGpu), out.probes.data());
    q.finish();
    st.readback_s = seconds_since(tr);
  } catch (const cl::Error& e) {
    try {
      q.finish();
    } catch (const cl::Error&) {
    }
    throw DeviceError(std::string("OpenCL: SES Contour-Buildup failed while ") + step + " (" + std::to_string(n) +
                      " atoms): " + cl_error_name(e.err()));
  }

  return out;
}

}  // namespace ocular::rt
