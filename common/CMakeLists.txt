# The shared scene, in floors: base < chem < traj < scene < render. Each floor is one
# library that depends only on the floors below it and on its own packages.
add_subdirectory(base)
add_subdirectory(chem)
add_subdirectory(traj)
add_subdirectory(scene)
add_subdirectory(render)
