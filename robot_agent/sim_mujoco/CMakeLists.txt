# satyrr::robot_sim_mujoco — the MuJoCo contact plant (MujocoPlant behind sim::Plant), its
# MJCF written from the robot model (model/satyrr.xml: that text for deploy/config), and
# make_plant(): the plant a SimConfig asks for. Not a pure core: it links MuJoCo (Debian's
# libmujoco-dev 2.2, headless: no GL needed to load and step).
find_package(mujoco 2.2 REQUIRED CONFIG)
# Debian's mujocoTargets.cmake names /usr/include/libqhull_r/ (a private build dependency,
# libqhull-dev) among the public include directories; MuJoCo's headers do not need it, and
# CMake refuses an imported target with a missing path: keep only the directories present.
get_target_property(_mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
set(_mujoco_present "")
foreach(dir IN LISTS _mujoco_includes)
  if(EXISTS "${dir}")
    list(APPEND _mujoco_present "${dir}")
  endif()
endforeach()
set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_mujoco_present}")
add_library(satyrr_robot_sim_mujoco STATIC
  src/mjcf.cpp
  src/mujoco_plant.cpp
  src/make_plant.cpp)
target_include_directories(satyrr_robot_sim_mujoco PUBLIC include)
target_link_libraries(satyrr_robot_sim_mujoco
  PUBLIC satyrr::robot_sim
  PRIVATE mujoco::mujoco satyrr::warnings)
add_library(satyrr::robot_sim_mujoco ALIAS satyrr_robot_sim_mujoco)
