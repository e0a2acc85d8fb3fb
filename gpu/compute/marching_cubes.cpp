#include "gpu/compute/marching_cubes.h"
#include "common/base/timer.h"
#include "common/base/math.h"

#include <tbb/parallel_sort.h>

#include <algorithm>
#include <chrono>
#include <string>

#include "common/base/error.h"
#include "gpu/compute/cl_program.h"
#include "gpu/compute/kernels/marching_cubes_tables.h"

namespace ocular::rt {

namespace {

constexpr size_t kGroup = 64;

}  // namespace

MarchingCubes::MarchingCubes(const ClContext& cl) : cl_(cl), scan_(cl) {
  cl::Program p = build_program(cl_, "marching_cubes.cl");
  classify_ = make_kernel(p, "mc_classify");
  compact_ = make_kernel(p, "mc_compact");
  emit_ = make_kernel(p, "mc_emit");
  dummy_ = cl::Buffer(cl_.context(), CL_MEM_READ_WRITE, 64);
}

void MarchingCubes::ensure(cl::Buffer& b, size_t& cap, size_t bytes) {
  bytes = std::max<size_t>(bytes, 16);
  if (bytes <= cap) return;
  const size_t c = (std::max(bytes, cap + cap / 2) + 63) / 64 * 64;
  b = cl::Buffer(cl_.context(), CL_MEM_READ_WRITE, c);
  cap = c;
}

TriangleMesh MarchingCubes::extract(const GaussianDensity& density, double isovalue, const MarchingCubesOptions& o,
                                    std::vector<int32_t>* atom_index, MarchingCubesStats* stats) {
  MarchingCubesStats st;
  TriangleMesh mesh;
  const DensityGridLayout& L = density.layout();
  mesh.origin_A = L.origin_A;
  if (atom_index) atom_index->clear();
  if (L.nx < 2 || L.ny < 2 || L.nz < 2) {
    if (stats) *stats = st;
    return mesh;
  }
  const size_t ncubes = size_t(L.nx - 1) * size_t(L.ny - 1) * size_t(L.nz - 1);
  st.cubes = ncubes;
  const bool attrs = density.has_attributes();
  const char* step = "classifying cubes";
  std::vector<float> pos, nrm, col;
  std::vector<int32_t> atoms;
  std::vector<uint32_t> keys;
  try {
    cl::CommandQueue& q = cl_.queue();
    auto t0 = Clock::now();
    cl_int4 dims;
    dims.s[0] = cl_int(L.nx), dims.s[1] = cl_int(L.ny), dims.s[2] = cl_int(L.nz), dims.s[3] = 0;
    ensure(cases_, cases_cap_, ncubes);
    ensure(flags_, flags_cap_, ncubes * sizeof(cl_uint));
    set_args(classify_, density.density_buffer(), dims, cl_float(isovalue), cl_uint(ncubes), cases_, flags_);
    q.enqueueNDRangeKernel(classify_, cl::NullRange, cl::NDRange(round_up(ncubes, kGroup)), cl::NDRange(kGroup));
    step = "scanning the active cubes";
    const uint32_t nactive = scan_.run(flags_, ncubes);
    st.active_cubes = nactive;
    if (nactive > 0) {
      if (uint64_t(nactive) * 3 * OCULAR_MC_MAX_TRIANGLES >= (uint64_t(1) << 32))
        throw InputError("marching cubes: " + std::to_string(nactive) +
                         " active cubes could give more than 2^32 vertices: use a larger grid spacing");
      step = "compacting the active cubes";
      ensure(active_, active_cap_, size_t(nactive) * sizeof(cl_uint));
      ensure(counts_, counts_cap_, size_t(nactive) * sizeof(cl_uint));
      set_args(compact_, cases_, flags_, cl_uint(ncubes), active_, counts_);
      q.enqueueNDRangeKernel(compact_, cl::NullRange, cl::NDRange(round_up(ncubes, kGroup)), cl::NDRange(kGroup));
      step = "scanning the vertex counts";
      const uint32_t nverts = scan_.run(counts_, nactive);
      st.vertices = nverts;
      st.triangles = nverts / 3;
      step = "emitting triangles";
      ensure(positions_, positions_cap_, size_t(nverts) * 3 * sizeof(cl_float));
      ensure(normals_, normals_cap_, size_t(nverts) * 3 * sizeof(cl_float));
      ensure(keys_, keys_cap_, size_t(nverts) * sizeof(cl_uint));
      if (attrs) {
        ensure(colors_, colors_cap_, size_t(nverts) * 3 * sizeof(cl_float));
        ensure(atoms_, atoms_cap_, size_t(nverts) * sizeof(cl_int));
      }
      set_args(emit_, density.density_buffer(), dims, cl_float(isovalue), cl_float(L.spacing_A), active_, counts_,
               cases_, cl_uint(nactive), attrs ? density.color_buffer() : dummy_,
               attrs ? density.atom_buffer() : dummy_, cl_int(attrs ? 1 : 0), positions_, normals_,
               attrs ? colors_ : dummy_, attrs ? atoms_ : dummy_, keys_);
      q.enqueueNDRangeKernel(emit_, cl::NullRange, cl::NDRange(round_up(nactive, kGroup)), cl::NDRange(kGroup));
      q.finish();
      st.device_s = seconds_since(t0);
      step = "reading the vertices back";
      t0 = Clock::now();
      pos.resize(size_t(nverts) * 3);
      nrm.resize(size_t(nverts) * 3);
      keys.resize(nverts);
      q.enqueueReadBuffer(positions_, CL_FALSE, 0, pos.size() * sizeof(float), pos.data());
      q.enqueueReadBuffer(normals_, CL_FALSE, 0, nrm.size() * sizeof(float), nrm.data());
      if (o.weld_vertices) q.enqueueReadBuffer(keys_, CL_FALSE, 0, keys.size() * sizeof(uint32_t), keys.data());
      if (attrs) {
        col.resize(size_t(nverts) * 3);
        atoms.resize(nverts);
        q.enqueueReadBuffer(colors_, CL_FALSE, 0, col.size() * sizeof(float), col.data());
        q.enqueueReadBuffer(atoms_, CL_FALSE, 0, atoms.size() * sizeof(int32_t), atoms.data());
      }
      q.finish();
      st.readback_s = seconds_since(t0);
    } else {
      q.finish();
      st.device_s = seconds_since(t0);
    }
  } catch (const cl::Error& e) {
    try {
      cl_.queue().finish();
    } catch (const cl::Error&) {
    }
    throw DeviceError(std::string("OpenCL: marching cubes failed while ") + step + " (" + std::to_string(ncubes) +
                      " cubes): " + cl_error_name(e.err()));
  }

  const size_t nv = st.vertices;
  if (nv == 0) {
    if (stats) *stats = st;
    return mesh;
  }
  auto put = [&](size_t dst, size_t src) {
    mesh.positions[dst] = Vec3f{pos[3 * src], pos[3 * src + 1], pos[3 * src + 2]};
    mesh.normals[dst] = Vec3f{nrm[3 * src], nrm[3 * src + 1], nrm[3 * src + 2]};
    if (attrs) {
      mesh.colors[dst] = Rgb(col[3 * src], col[3 * src + 1], col[3 * src + 2]);
      if (atom_index) (*atom_index)[dst] = atoms[src];
    }
  };
  if (!o.weld_vertices) {
    mesh.positions.resize(nv);
    mesh.normals.resize(nv);
    if (attrs) mesh.colors.resize(nv);
    if (atom_index) atom_index->assign(nv, -1);
    for (size_t v = 0; v < nv; ++v) put(v, v);
    mesh.indices.resize(nv);
    for (size_t v = 0; v < nv; ++v) mesh.indices[v] = uint32_t(v);
  } else {
    const auto tw = Clock::now();
    // Sort (key, corner) pairs; equal keys are the same vertex.
    std::vector<uint64_t> order(nv);
    for (size_t v = 0; v < nv; ++v) order[v] = (uint64_t(keys[v]) << 32) | uint64_t(v);
    tbb::parallel_sort(order.begin(), order.end());
    size_t unique = 0;
    for (size_t r = 0; r < nv; ++r)
      if (r == 0 || (order[r] >> 32) != (order[r - 1] >> 32)) ++unique;
    mesh.positions.resize(unique);
    mesh.normals.resize(unique);
    if (attrs) mesh.colors.resize(unique);
    if (atom_index) atom_index->assign(unique, -1);
    mesh.indices.resize(nv);
    size_t id = 0;
    for (size_t r = 0; r < nv; ++r) {
      const size_t corner = size_t(order[r] & 0xffffffffu);
      if (r > 0 && (order[r] >> 32) != (order[r - 1] >> 32)) ++id;
      if (r == 0 || (order[r] >> 32) != (order[r - 1] >> 32)) put(id, corner);
      mesh.indices[corner] = uint32_t(id);
    }
    st.vertices = unique;
    st.weld_s = seconds_since(tw);
  }
  if (stats) *stats = st;
  return mesh;
}

}  // namespace ocular::rt
