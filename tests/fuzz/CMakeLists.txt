# libFuzzer targets (clang only; tools/dev fuzz configures build-fuzz with the `fuzz` preset).
# glint_core and the plugins are compiled with coverage instrumentation (-fsanitize=
# fuzzer-no-link, set for the whole build in the top-level CMakeLists.txt); each target links
# libFuzzer's main.
foreach(target yaml_scene gltf pov exr)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE glint_core)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzz_${target} ${GLINT_PLUGIN_TARGETS})
endforeach()
# fuzz_gltf's Draco seed (tests/data/gltf/draco_sphere.glb) decodes through glint_draco.so.
if(GLINT_DRACO_TARGET)
  add_dependencies(fuzz_gltf ${GLINT_DRACO_TARGET})
endif()
