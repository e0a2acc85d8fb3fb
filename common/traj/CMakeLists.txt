# Trajectories (trajectory.h): own readers for XTC, TRR, DCD and multi-model PDB, each
# indexing its file on open; no library that may exit the process (README, "Trajectories").
add_library(ocular_traj STATIC
  frame_range.cpp
  pbc_unwrap.cpp
  pdb_models_reader.cpp
  read_ahead_reader.cpp
  superposition.cpp
  trajectory.cpp
  trajectory_format.cpp
  # xdr: XTC, TRR
  xdr_reader.cpp xtc_reader.cpp trr_reader.cpp
  # dcd
  dcd_reader.cpp
)
find_package(Threads REQUIRED)
target_link_libraries(ocular_traj PUBLIC ocular_chem Threads::Threads)
