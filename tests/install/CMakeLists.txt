# The install and the Debian package (packaging/CMakeLists.txt), label
# "install": install_stage installs the build into a staging root (DESTDIR,
# prefix /usr) in this build folder, and the three tests after it check that
# root; install_deb_test builds the .deb with cpack. A test whose tool is
# missing skips (exit 77) and says which Debian package has it
# (scripts/install_deps.sh installs them all).
set(script ${CMAKE_CURRENT_SOURCE_DIR}/install_check.sh)
set(work ${CMAKE_CURRENT_BINARY_DIR})
set(args ${CMAKE_BINARY_DIR} ${work} ${CMAKE_COMMAND})

add_test(NAME install_stage COMMAND ${script} stage ${args})
set_tests_properties(install_stage PROPERTIES FIXTURES_SETUP rgbd_staged)
foreach(check staged desktop man)
  add_test(NAME install_${check}_test COMMAND ${script} ${check} ${args})
  set_tests_properties(install_${check}_test PROPERTIES FIXTURES_REQUIRED rgbd_staged)
endforeach()
set(tests install_stage install_staged_test install_desktop_test install_man_test)

# The package is made from the optimized build only: a sanitizer build's would
# need the sanitizer runtimes and is never shipped. cpack installs the build
# (it does not build) and strips and compresses it.
if(NOT RGBD_SANITIZE)
  add_test(NAME install_deb_test COMMAND ${script} deb ${args} ${CMAKE_CPACK_COMMAND})
  list(APPEND tests install_deb_test)
endif()
set_tests_properties(${tests} PROPERTIES
  LABELS install
  SKIP_RETURN_CODE 77
  TIMEOUT 300)
# install_stage and cpack both run the build's install script, which writes
# the build folder's install_manifest.txt: one at a time.
set_tests_properties(install_stage PROPERTIES RESOURCE_LOCK rgbd_install_manifest)
if(NOT RGBD_SANITIZE)
  set_tests_properties(install_deb_test PROPERTIES RESOURCE_LOCK rgbd_install_manifest)
endif()
