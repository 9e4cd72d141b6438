# The Debian package: `cmake --build build --target package` writes build/busboy_<version>_amd64.deb
# (CPack's DEB generator). It installs the tools to /usr/bin, the URDFs, meshes and cell files to
# /usr/share/busboy (where resourceDirectory() finds them beside bin/), the desktop entry with its
# icon, the AppStream metainfo and a man page per tool made from its --help.
include(GNUInstallDirs)

set(busboy_tools busboy busboy-eval busboy-detect busboy-frames busboy-perception-bench busboy-render busboy-ursim)
install(TARGETS ${busboy_tools} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/urdf ${PROJECT_SOURCE_DIR}/resources/meshes
                  ${PROJECT_SOURCE_DIR}/resources/cells
        DESTINATION ${CMAKE_INSTALL_DATADIR}/busboy)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

# The desktop entry and AppStream metainfo, under the application's id.
set(busboy_app_id org.busboy.Busboy)
configure_file(desktop/${busboy_app_id}.metainfo.xml ${CMAKE_CURRENT_BINARY_DIR}/${busboy_app_id}.metainfo.xml @ONLY)
install(FILES desktop/${busboy_app_id}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${busboy_app_id}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)

# The icon: the SVG as drawn, and PNGs rendered from it for the sizes desktops look for.
install(FILES desktop/busboy.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
find_program(BUSBOY_RSVG_CONVERT rsvg-convert)
find_program(BUSBOY_HELP2MAN help2man)
find_program(BUSBOY_GZIP gzip)
if(NOT BUSBOY_RSVG_CONVERT OR NOT BUSBOY_HELP2MAN OR NOT BUSBOY_GZIP)
  message(WARNING "rsvg-convert, help2man or gzip not found (packages librsvg2-bin, help2man, gzip): "
                  "the package will lack the PNG icons or the man pages")
endif()
set(busboy_package_files)
if(BUSBOY_RSVG_CONVERT)
  foreach(size 16 24 32 48 64 128 256 512)
    set(png ${CMAKE_CURRENT_BINARY_DIR}/icons/${size}x${size}/busboy.png)
    add_custom_command(OUTPUT ${png}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/icons/${size}x${size}
      COMMAND ${BUSBOY_RSVG_CONVERT} -w ${size} -h ${size} -o ${png} ${CMAKE_CURRENT_SOURCE_DIR}/desktop/busboy.svg
      DEPENDS desktop/busboy.svg VERBATIM)
    list(APPEND busboy_package_files ${png})
    install(FILES ${png} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
  endforeach()
endif()

# A man page per tool, from its --help (help2man), gzipped as Debian wants them. The version is
# given rather than read from --version, which also names the build tree's resources folder.
set(busboy_man_summary_busboy "operator console and digital twin of a table-clearing UR5 cell")
set(busboy_man_summary_busboy-eval "evaluate table-clearing policies over generated scenes (the paper's Table I)")
set(busboy_man_summary_busboy-detect "detect the tableware in one RGB-D frame folder")
set(busboy_man_summary_busboy-frames "import and list recordings of camera frames")
set(busboy_man_summary_busboy-perception-bench "measure perception against the twin's ground truth")
set(busboy_man_summary_busboy-render "render the digital twin's cell to PNG images")
set(busboy_man_summary_busboy-ursim "emulate a UR controller and its Robotiq gripper on loopback")
if(BUSBOY_HELP2MAN AND BUSBOY_GZIP)
  foreach(tool ${busboy_tools})
    set(page ${CMAKE_CURRENT_BINARY_DIR}/man/${tool}.1)
    add_custom_command(OUTPUT ${page}.gz
      COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/man
      COMMAND ${CMAKE_COMMAND} -E env --unset=BUSBOY_RESOURCES QT_QPA_PLATFORM=offscreen
              ${BUSBOY_HELP2MAN} --no-info --section=1 --version-string=${PROJECT_VERSION}
              --name=${busboy_man_summary_${tool}} --output=${page} $<TARGET_FILE:${tool}>
      COMMAND ${BUSBOY_GZIP} -9nf ${page}
      DEPENDS ${tool} VERBATIM)
    list(APPEND busboy_package_files ${page}.gz)
    install(FILES ${page}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  endforeach()
endif()
add_custom_target(busboy_package_files ALL DEPENDS ${busboy_package_files})

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME busboy)
set(CPACK_PACKAGE_VENDOR "busboy developers")
set(CPACK_PACKAGE_CONTACT "busboy developers <busboy@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_DESCRIPTION
    "busboy drives a UR5 arm with a Robotiq 2F-85 gripper under an overhead RealSense D455 that clears\n"
    "cups, bowls and utensils into a bin in few trips. Its Qt console shows the camera with the detected\n"
    "tableware, a 3D twin of the cell and the plan, and logs every run; busboy-eval evaluates policies\n"
    "headless on the simulated cell; busboy-ursim emulates the controller.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # busboy_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# What the tools load at run time without linking it, which shlibdeps cannot see: Qt's SQLite
# driver (the run log), Mesa's EGL and DRI drivers (the twin's rendering), a font for --offscreen.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libqt5sql5-sqlite, libegl-mesa0, libgl1-mesa-dri, fonts-dejavu-core")
include(CPack)
