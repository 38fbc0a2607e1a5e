# `cmake --install` and `cpack -G DEB`: the binary, its man pages and bash
# completion (generated from its --help), the desktop entry and hicolor icons,
# the docs. Nothing of tests/ or bench/ is installed.
include(GNUInstallDirs)

install(TARGETS rgbdtrack RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Man pages and completion from the built binary's help, regenerated whenever
# the binary is (packaging/generate_cli_docs.cmake). The directory is written
# whole, one page a subcommand, so it is installed as a directory.
set(cli_docs_dir ${CMAKE_CURRENT_BINARY_DIR}/cli_docs)
add_custom_command(
  OUTPUT ${cli_docs_dir}/stamp
  COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:rgbdtrack> -DOUT_DIR=${cli_docs_dir}
          -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/generate_cli_docs.cmake
  COMMAND ${CMAKE_COMMAND} -E touch ${cli_docs_dir}/stamp
  DEPENDS rgbdtrack ${CMAKE_CURRENT_SOURCE_DIR}/generate_cli_docs.cmake
  COMMENT "Generating the man pages and bash completion from rgbdtrack --help"
  VERBATIM)
add_custom_target(rgbd_cli_docs ALL DEPENDS ${cli_docs_dir}/stamp)
install(DIRECTORY ${cli_docs_dir}/man1 DESTINATION ${CMAKE_INSTALL_MANDIR})
install(FILES ${cli_docs_dir}/completion/rgbdtrack
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)

# As in the source tree (README.md, docs/guide.md and the README's pictures),
# so that their links between each other work where they are installed.
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES ${PROJECT_SOURCE_DIR}/docs/guide.md ${PROJECT_SOURCE_DIR}/docs/annotator.jpg
              ${PROJECT_SOURCE_DIR}/docs/success_test.png ${PROJECT_SOURCE_DIR}/docs/real_carton.jpg
        DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)

if(RGBD_BUILD_GUI)
  # The icon in the hicolor theme's sizes, rendered from the SVG by Qt's SVG
  # module (a dependency already) in a build-time tool, plus the SVG itself.
  set(icon_svg ${PROJECT_SOURCE_DIR}/resources/icons/rgbdtrack.svg)
  set(icon_sizes 16 32 48 64 128 256)
  set(icon_dir ${CMAKE_CURRENT_BINARY_DIR}/icons)
  add_executable(rgbd_render_icon render_icon.cc)
  target_link_libraries(rgbd_render_icon PRIVATE Qt5::Svg Qt5::Gui)
  # A build tool: kept out of bin/, where the programs are.
  set_target_properties(rgbd_render_icon PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set(icon_pngs "")
  foreach(size IN LISTS icon_sizes)
    list(APPEND icon_pngs ${icon_dir}/${size}.png)
    install(FILES ${icon_dir}/${size}.png
            DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps
            RENAME rgbdtrack.png)
  endforeach()
  # A sanitizer build's tool would report Qt's process-lifetime allocations.
  add_custom_command(
    OUTPUT ${icon_pngs}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${icon_dir}
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0
            $<TARGET_FILE:rgbd_render_icon> ${icon_svg} ${icon_dir} ${icon_sizes}
    DEPENDS rgbd_render_icon ${icon_svg}
    COMMENT "Rendering the hicolor icons from rgbdtrack.svg"
    VERBATIM)
  add_custom_target(rgbd_icons ALL DEPENDS ${icon_pngs})
  install(FILES ${icon_svg} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
  install(FILES rgbdtrack.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
endif()

# cpack -G DEB (README "Install"): the runtime dependencies are computed by
# dpkg-shlibdeps (Debian package dpkg-dev) from the libraries the binary links.
set(RGBD_PACKAGE_MAINTAINER "rgbdtrack maintainers <rgbdtrack@example.org>"
    CACHE STRING "Maintainer field of the Debian package")
set(CPACK_PACKAGE_NAME rgbdtrack)
set(CPACK_PACKAGE_VENDOR rgbdtrack)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "annotate, track and benchmark RGBD (colour + depth) video")
string(CONCAT CPACK_PACKAGE_DESCRIPTION
  "A desktop tool for RGBD video: annotate sequences frame by frame, run\n"
  "trackers, and benchmark them with the protocol of the Princeton Tracking\n"
  "Benchmark. One binary, rgbdtrack, with subcommands: annotate, synth, info,\n"
  "eval, track, tune, effort, convert, keys.")
set(CPACK_PACKAGE_CONTACT "${RGBD_PACKAGE_MAINTAINER}")
set(CPACK_GENERATOR DEB)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${RGBD_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # rgbdtrack_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "bash-completion")
include(CPack)
