# Fails when a source file includes a header of a library it must not use
# (DESIGN.md section 1): app -> ui -> annotation -> tracking, and inside
# tracking core <- io <- {trackers, eval, synth}, the last three not using
# each other, and tune above trackers and eval (it scores trackers as eval
# does). Qt and VTK only in ui/ and app/.
#   cmake -DSOURCE_DIR=<repo> -P layering_check.cmake
# Prints every offending line as file:line and exits non-zero.
if(NOT SOURCE_DIR)
  message(FATAL_ERROR "layering_check: pass -DSOURCE_DIR=<repository root>")
endif()

# Which project folders a folder's sources may include, itself included.
set(allowed_tracking/core "tracking/core")
set(allowed_tracking/io "tracking/core;tracking/io")
set(allowed_tracking/trackers "tracking/core;tracking/io;tracking/trackers")
set(allowed_tracking/eval "tracking/core;tracking/io;tracking/eval")
set(allowed_tracking/synth "tracking/core;tracking/io;tracking/synth")
set(allowed_tracking/tune "tracking/core;tracking/io;tracking/trackers;tracking/eval;tracking/tune")
set(tracking_all "tracking/core;tracking/io;tracking/trackers;tracking/eval;tracking/synth;tracking/tune")
set(allowed_annotation "${tracking_all};annotation")
set(allowed_ui "${tracking_all};annotation;ui")
set(allowed_app "${tracking_all};annotation;ui;app")
set(layers tracking/core tracking/io tracking/trackers tracking/eval tracking/synth tracking/tune annotation ui app)
# Folders whose sources must not include Qt or VTK.
set(toolkit_free tracking/core tracking/io tracking/trackers tracking/eval tracking/synth tracking/tune annotation)

set(violations 0)
set(checked 0)
foreach(layer IN LISTS layers)
  file(GLOB_RECURSE sources RELATIVE "${SOURCE_DIR}"
       "${SOURCE_DIR}/${layer}/*.h" "${SOURCE_DIR}/${layer}/*.cc")
  list(FIND toolkit_free "${layer}" toolkit_index)
  foreach(source IN LISTS sources)
    math(EXPR checked "${checked} + 1")
    file(STRINGS "${SOURCE_DIR}/${source}" lines)
    set(line_number 0)
    foreach(line IN LISTS lines)
      math(EXPR line_number "${line_number} + 1")
      if(NOT line MATCHES "^[ \t]*#[ \t]*include[ \t]*([<\"])([^>\"]+)")
        continue()
      endif()
      set(delimiter "${CMAKE_MATCH_1}")
      set(header "${CMAKE_MATCH_2}")
      if(delimiter STREQUAL "\"")
        # A project header: its folder (two levels under tracking/, one elsewhere).
        if(header MATCHES "^(tracking/[a-z_]+)/")
          set(folder "${CMAKE_MATCH_1}")
        elseif(header MATCHES "^([a-z_]+)/")
          set(folder "${CMAKE_MATCH_1}")
        else()
          message("${source}:${line_number}: include by project path, not \"${header}\"")
          math(EXPR violations "${violations} + 1")
          continue()
        endif()
        list(FIND allowed_${layer} "${folder}" allowed_index)
        if(allowed_index EQUAL -1)
          message("${source}:${line_number}: ${layer} must not include ${header}")
          math(EXPR violations "${violations} + 1")
        endif()
      elseif(toolkit_index GREATER -1 AND header MATCHES "^(Q[A-Za-z]*|vtk[A-Za-z0-9_]*)(/|\\.h|$)")
        message("${source}:${line_number}: ${layer} must not include the toolkit header <${header}>")
        math(EXPR violations "${violations} + 1")
      endif()
    endforeach()
  endforeach()
endforeach()

if(checked LESS 50)
  message(FATAL_ERROR "layering_check: only ${checked} sources found under ${SOURCE_DIR}")
endif()
if(violations GREATER 0)
  message(FATAL_ERROR "layering_check: ${violations} include(s) against the layering")
endif()
message("layering_check: ${checked} sources, every include follows the layering")
