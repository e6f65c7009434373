# Builds ODE 0.16.2 (fetched by fetch-ode.sh into third_party/, never committed) and Airtime's
# simulation core, either for WebAssembly (under emcmake) or natively (for debugging and profiling).
cmake_minimum_required(VERSION 3.16)
project(airtime_sim CXX C)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

set(ODE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/third_party/ode-0.16.2)
if(NOT EXISTS ${ODE_DIR}/CMakeLists.txt)
  message(FATAL_ERROR "ODE source missing: run wasm/fetch-ode.sh first")
endif()

# ODE's options, forced. Double precision; no threads (the browser build has no pthreads);
# trimesh through OPCODE (terrain meshes); no libccd, demos or tests: the character is capsules,
# boxes and spheres, terrain boxes, planes, height fields and triangle meshes.
set(BUILD_SHARED_LIBS OFF CACHE BOOL "" FORCE)
set(ODE_DOUBLE_PRECISION ON CACHE BOOL "" FORCE)   # Emscripten's 4-byte pointers would default it OFF
set(ODE_NO_THREADING_INTF ON CACHE BOOL "" FORCE)
set(ODE_NO_BUILTIN_THREADING_IMPL ON CACHE BOOL "" FORCE)
set(ODE_WITH_OU OFF CACHE BOOL "" FORCE)
set(ODE_WITH_DEMOS OFF CACHE BOOL "" FORCE)
set(ODE_WITH_TESTS OFF CACHE BOOL "" FORCE)
set(ODE_WITH_LIBCCD OFF CACHE BOOL "" FORCE)
set(ODE_WITH_OPCODE ON CACHE BOOL "" FORCE)
set(ODE_WITH_GIMPACT OFF CACHE BOOL "" FORCE)
set(ODE_NO_TRIMESH OFF CACHE BOOL "" FORCE)
add_subdirectory(${ODE_DIR} ode EXCLUDE_FROM_ALL)
if(EMSCRIPTEN)
  # Wasm SIMD (Chromium 91, Firefox 89, Safari 16.4 and later) for the SOR row update's pairs of
  # doubles (patches/ode-quickstep-row-pairs.patch). Natively the pairs are SSE2, x86-64's baseline.
  target_compile_options(ODE PRIVATE -msimd128)
endif()

# Every allocation passes through api.cpp's counter (sim_allocation_count).
set(COUNT_ALLOCATIONS -Wl,--wrap=malloc -Wl,--wrap=realloc)

set(CORE_SOURCES src/simulation.cpp src/body.cpp src/contact.cpp src/media.cpp src/control.cpp src/sensors.cpp src/probe.cpp src/api.cpp)

if(EMSCRIPTEN)
  add_executable(airtime_sim ${CORE_SOURCES})
  set(EXPORTS
    _sim_abi_version _sim_io_ptr _sim_last_error _sim_build_ptr
    _sim_begin _sim_add_body _sim_add_joint _sim_add_static _sim_add_contact_material _sim_set_contact_edge _sim_edge_ptr _sim_set_water _sim_set_air _sim_set_balance_config _sim_set_self_collision _sim_set_touchdown_sensor _sim_set_stabilizer _sim_set_run_end _sim_enable_stabilizer _sim_stabilizer_ptr _sim_set_probe _sim_write_probe _sim_probe_ptr _sim_set_profile _sim_profile_ptr _sim_allocation_count _sim_sensor_ptr _sim_add_grip _sim_add_channel_drive _sim_set_channels _sim_channel_ptr
    _sim_finalize _sim_reset _sim_set_targets _sim_set_balance _sim_set_gain_scale _sim_set_grips _sim_grip_count _sim_grip_engaged _sim_step
    _sim_status _sim_time _sim_step_count _sim_body_count _sim_dof_count
    _sim_frame_ptr _sim_write_frame _sim_state_ptr _sim_write_state _sim_touch_ptr _sim_touching_count _sim_touching_mask
    _sim_dof_angle_ptr _sim_write_dof_angles _sim_dof_target_ptr _sim_metrics_ptr _sim_blowup_ptr
    _sim_snapshot_size _sim_snapshot_ptr _sim_snapshot_save _sim_snapshot_load _sim_state_hash)
  string(REPLACE ";" "," EXPORTS_CSV "${EXPORTS}")
  set_target_properties(airtime_sim PROPERTIES SUFFIX ".mjs")
  target_link_options(airtime_sim PRIVATE
    -O3
    -sMODULARIZE=1 -sEXPORT_ES6=1 -sEXPORT_NAME=createAirtimeModule
    # 3.1.6's ES6 glue breaks under Node ESM when 'node' is in ENVIRONMENT (__dirname); Node gets
    # the .wasm bytes through wasmBinary instead.
    -sENVIRONMENT=web,worker
    # A fixed heap: views made from the exported pointers never detach.
    -sINITIAL_MEMORY=33554432 -sALLOW_MEMORY_GROWTH=0
    -sTOTAL_STACK=2097152   # ODE allocas its step matrices on the stack
    -sFILESYSTEM=0
    -sEXPORTED_FUNCTIONS=${EXPORTS_CSV}
    -sEXPORTED_RUNTIME_METHODS=HEAPF64,HEAPF32,HEAP32,HEAPU8,UTF8ToString
    -sINCOMING_MODULE_JS_API=wasmBinary,locateFile,onAbort,print,printErr
    ${COUNT_ALLOCATIONS})
else()
  add_library(airtime_core STATIC ${CORE_SOURCES})
  target_link_libraries(airtime_core PUBLIC ODE)
  target_include_directories(airtime_core PUBLIC include PRIVATE ${ODE_DIR}/ode/src ${CMAKE_CURRENT_BINARY_DIR}/ode/ode/src)
  add_executable(airtime_native_check native/native_check.cpp)
  target_link_libraries(airtime_native_check PRIVATE airtime_core)
  target_link_options(airtime_native_check PRIVATE ${COUNT_ALLOCATIONS})
  add_executable(airtime_replay native/replay.cpp)
  target_link_libraries(airtime_replay PRIVATE airtime_core)
  target_link_options(airtime_replay PRIVATE ${COUNT_ALLOCATIONS})
endif()

if(EMSCRIPTEN)
  target_link_libraries(airtime_sim PRIVATE ODE)
  target_include_directories(airtime_sim PRIVATE include ${ODE_DIR}/ode/src ${CMAKE_CURRENT_BINARY_DIR}/ode/ode/src)
  target_compile_options(airtime_sim PRIVATE -O3)
endif()
