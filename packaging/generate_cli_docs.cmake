# Writes the man pages and the bash completion of rgbdtrack from the CLI11
# help of the built binary, so neither can drift from the options:
#   OUT_DIR/man1/rgbdtrack.1.gz, OUT_DIR/man1/rgbdtrack-<subcommand>.1.gz (one
#   a subcommand; gzip -9, as Debian's policy asks; the roff itself is kept in
#   OUT_DIR/roff), OUT_DIR/completion/rgbdtrack (bash).
#   cmake -DBINARY=<rgbdtrack> -DOUT_DIR=<dir> -DVERSION=<x.y.z> -P generate_cli_docs.cmake
# The subcommands are those the binary's --help lists. Help needs no display
# (no Qt is started before a subcommand runs).
#
# CLI11 (2.1) prints an option as its name column padded to 30 characters and
# then its description; a name of 28 or more characters is followed by the
# description on the next line, indented by 30. Continuation lines are
# indented by 30 too. That fixed column is what is parsed here.
cmake_minimum_required(VERSION 3.16)
foreach(var BINARY OUT_DIR VERSION)
  if(NOT ${var})
    message(FATAL_ERROR "generate_cli_docs: pass -D${var}=")
  endif()
endforeach()

set(kColumn 30)
# CMake lists split on ';' but not inside [...]; both appear in help text.
set(kSemi "@RGBD_SEMI@")
set(kOpen "@RGBD_OPEN@")
set(kClose "@RGBD_CLOSE@")

# The help of `rgbdtrack ARGS... --help` as a list of lines (markers for ; [ ]).
# The demo folder's default names the build machine's home: the page shows
# the usual ~/.cache instead.
function(help_lines out)
  execute_process(
    COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY
            --unset=QT_QPA_PLATFORM "XDG_CACHE_HOME=~/.cache" ${BINARY} ${ARGN} --help
    OUTPUT_VARIABLE text
    ERROR_VARIABLE error
    RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "generate_cli_docs: `rgbdtrack ${ARGN} --help` failed (${rc}): ${error}")
  endif()
  string(REPLACE ";" "${kSemi}" text "${text}")
  string(REPLACE "[" "${kOpen}" text "${text}")
  string(REPLACE "]" "${kClose}" text "${text}")
  string(REPLACE "\n" ";" text "${text}")
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

function(restore_markers var)
  string(REPLACE "${kSemi}" ";" text "${${var}}")
  string(REPLACE "${kOpen}" "[" text "${text}")
  string(REPLACE "${kClose}" "]" text "${text}")
  set(${var} "${text}" PARENT_SCOPE)
endfunction()

# Text safe for roff: backslashes escaped, a line never starting with a
# control character, and '-' a minus sign (so that options such as --view
# render as typed, not with hyphens, and can be copied).
function(roff_text var)
  set(text "${${var}}")
  restore_markers(text)
  string(REPLACE "\\" "\\e" text "${text}")
  string(REPLACE "-" "\\-" text "${text}")
  # A break point after a comma inside a word (a long a,b,c list).
  string(REGEX REPLACE ",([^ \n])" ",\\\\:\\1" text "${text}")
  string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" text "${text}")
  set(${var} "${text}" PARENT_SCOPE)
endfunction()

# Parses the help lines of `rgbdtrack [command]` into: <prefix>_description,
# _usage (the arguments after the command's name), _footer, _sections (names,
# in order), and for each section i: <prefix>_section_<i>_entries (count),
# _entry_<i>_<j>_name, _entry_<i>_<j>_desc.
function(parse_help prefix command lines)
  set(description "")
  set(usage "")
  set(footer "")
  set(sections "")
  set(section -1)
  set(entry -1)
  set(state description)
  foreach(line IN LISTS lines)
    if(state STREQUAL "description")
      # "Usage: /path/to/rgbdtrack [sub] ARGS": ARGS.
      if(line MATCHES "^Usage: [^ ]+ ?(.*)$")
        set(usage "${CMAKE_MATCH_1}")
        if(NOT command STREQUAL "")
          string(REGEX REPLACE "^${command} ?" "" usage "${usage}")
        endif()
        set(state body)
      else()
        string(APPEND description "${line}\n")
      endif()
      continue()
    endif()
    if(line STREQUAL "")
      if(state STREQUAL "footer")
        string(APPEND footer "\n")
      endif()
      set(entry -1)
      continue()
    endif()
    if(state STREQUAL "body" AND line MATCHES "^([A-Z][A-Za-z ]*):$")
      math(EXPR section "${section} + 1")
      list(APPEND sections "${CMAKE_MATCH_1}")
      set(${prefix}_section_${section}_entries 0 PARENT_SCOPE)
      set(entries_${section} 0)
      set(entry -1)
      continue()
    endif()
    if(state STREQUAL "body" AND section GREATER -1 AND line MATCHES "^  ")
      string(LENGTH "${line}" length)
      if(line MATCHES "^                              ")  # kColumn spaces: continuation
        if(entry GREATER -1)
          string(SUBSTRING "${line}" ${kColumn} -1 more)
          set(key ${prefix}_entry_${section}_${entry}_desc)
          if("${${key}}" STREQUAL "")
            set(${key} "${more}")
          else()
            set(${key} "${${key}}\n${more}")
          endif()
          set(${key} "${${key}}" PARENT_SCOPE)
        endif()
        continue()
      endif()
      set(entry ${entries_${section}})
      math(EXPR next "${entry} + 1")
      set(entries_${section} ${next})
      set(${prefix}_section_${section}_entries ${next} PARENT_SCOPE)
      # A short name is padded with spaces to the column; a line whose
      # character before the column is not a space is a long name alone.
      if(length GREATER kColumn)
        math(EXPR before "${kColumn} - 1")
        string(SUBSTRING "${line}" ${before} 1 pad)
      endif()
      if(length GREATER kColumn AND pad STREQUAL " ")
        string(SUBSTRING "${line}" 0 ${kColumn} name)
        string(SUBSTRING "${line}" ${kColumn} -1 desc)
      else()
        set(name "${line}")
        set(desc "")
      endif()
      string(STRIP "${name}" name)
      set(${prefix}_entry_${section}_${entry}_name "${name}")
      set(${prefix}_entry_${section}_${entry}_desc "${desc}")
      set(${prefix}_entry_${section}_${entry}_name "${name}" PARENT_SCOPE)
      set(${prefix}_entry_${section}_${entry}_desc "${desc}" PARENT_SCOPE)
      continue()
    endif()
    # Anything else after the sections is the footer.
    set(state footer)
    string(APPEND footer "${line}\n")
  endforeach()
  string(STRIP "${description}" description)
  string(STRIP "${footer}" footer)
  set(${prefix}_description "${description}" PARENT_SCOPE)
  set(${prefix}_usage "${usage}" PARENT_SCOPE)
  set(${prefix}_footer "${footer}" PARENT_SCOPE)
  set(${prefix}_sections "${sections}" PARENT_SCOPE)
endfunction()

# 0;1;...;n-1 for the n entries of section `index` (empty when none).
function(entry_indices prefix index out)
  set(indices "")
  set(count "${${prefix}_section_${index}_entries}")
  set(j 0)
  while(j LESS count)
    list(APPEND indices ${j})
    math(EXPR j "${j} + 1")
  endwhile()
  set(${out} "${indices}" PARENT_SCOPE)
endfunction()

# An entry's name column split into its names ("-h,--help") and the rest
# ("TEXT:FILE ... REQUIRED").
function(split_entry_name name names_out rest_out)
  if(name MATCHES "^([^ ]+) (.*)$")
    set(${names_out} "${CMAKE_MATCH_1}" PARENT_SCOPE)
    set(${rest_out} "${CMAKE_MATCH_2}" PARENT_SCOPE)
  else()
    set(${names_out} "${name}" PARENT_SCOPE)
    set(${rest_out} "" PARENT_SCOPE)
  endif()
endfunction()

# Writes one man page, OUT_DIR/roff/<page>.1 and OUT_DIR/man1/<page>.1.gz.
# command: "rgbdtrack" or "rgbdtrack track"; see_also: the pages named under
# SEE ALSO.
function(write_man_page command prefix see_also)
  string(REPLACE " " "-" page "${command}")
  string(TOUPPER "${page}" title)
  set(description "${${prefix}_description}")
  if(command STREQUAL "rgbdtrack")
    string(REGEX REPLACE "^rgbdtrack: " "" description "${description}")
    string(APPEND description "\n\nOne binary with subcommands; each has its own page, "
           "rgbdtrack-SUBCOMMAND(1), and prints its options with "
           "`rgbdtrack SUBCOMMAND --help`.")
  endif()
  roff_text(description)
  string(REGEX REPLACE "\n\n+" "\n.PP\n" description "${description}")
  # The first sentence (line) of the description is the page's NAME line.
  string(REGEX REPLACE "\n.*" "" summary "${description}")
  set(usage "${${prefix}_usage}")
  roff_text(usage)

  set(man ".\\\" Generated from `${command} --help` by packaging/generate_cli_docs.cmake.\n")
  string(APPEND man ".TH ${title} 1 \"\" \"rgbdtrack ${VERSION}\" \"User Commands\"\n")
  # No hyphenation, left-aligned: file names and option lists stay whole.
  string(APPEND man ".nh\n.ad l\n")
  string(APPEND man ".SH NAME\n${page} \\- ${summary}\n")
  string(APPEND man ".SH SYNOPSIS\n.B ${command}\n${usage}\n")
  string(APPEND man ".SH DESCRIPTION\n${description}\n")
  if(NOT "${${prefix}_footer}" STREQUAL "")
    set(footer "${${prefix}_footer}")
    roff_text(footer)
    string(REGEX REPLACE "\n\n+" "\n.PP\n" footer "${footer}")
    string(APPEND man ".PP\n${footer}\n")
  endif()
  set(index 0)
  foreach(section IN LISTS ${prefix}_sections)
    if(section STREQUAL "Positionals")
      set(heading "ARGUMENTS")
    elseif(section STREQUAL "Subcommands")
      set(heading "COMMANDS")
    else()
      string(TOUPPER "${section}" heading)
    endif()
    string(APPEND man ".SH ${heading}\n")
    entry_indices(${prefix} ${index} indices)
    foreach(j IN LISTS indices)
      split_entry_name("${${prefix}_entry_${index}_${j}_name}" names rest)
      roff_text(names)
      roff_text(rest)
      string(REPLACE ",\\:" "\\fR, \\fB" names "${names}")
      set(desc "${${prefix}_entry_${index}_${j}_desc}")
      roff_text(desc)
      if(section STREQUAL "Subcommands")
        string(APPEND desc "\n.br\nSee \\fBrgbdtrack\\-${names}\\fR(1).")
      endif()
      if(rest STREQUAL "")
        string(APPEND man ".TP\n\\fB${names}\\fR\n${desc}\n")
      else()
        string(APPEND man ".TP\n\\fB${names}\\fR \\fI${rest}\\fR\n${desc}\n")
      endif()
    endforeach()
    math(EXPR index "${index} + 1")
  endforeach()
  string(APPEND man ".SH SEE ALSO\n")
  set(refs "")
  foreach(ref IN LISTS see_also)
    string(REPLACE "-" "\\-" ref "${ref}")
    list(APPEND refs "\\fB${ref}\\fR(1)")
  endforeach()
  list(JOIN refs ",\n" refs)
  string(APPEND man "${refs}\n.PP\n")
  string(APPEND man "The user guide, \\fIdocs/guide.md\\fR, and \\fIREADME.md\\fR in the "
                    "documentation folder (\\fIshare/doc/rgbdtrack\\fR).\n")
  file(WRITE "${OUT_DIR}/roff/${page}.1" "${man}")
  file(ARCHIVE_CREATE OUTPUT "${OUT_DIR}/man1/${page}.1.gz" PATHS "${OUT_DIR}/roff/${page}.1"
       FORMAT raw COMPRESSION GZip COMPRESSION_LEVEL 9)
endfunction()

# The option names of a parsed help (every section but Positionals and
# Subcommands), and the completions of the values of those with a set of
# choices: "--view=color depth blend side".
function(completion_words prefix words_out values_out)
  set(words "")
  set(values "")
  set(index 0)
  foreach(section IN LISTS ${prefix}_sections)
    if(NOT section STREQUAL "Positionals" AND NOT section STREQUAL "Subcommands")
      entry_indices(${prefix} ${index} indices)
      foreach(j IN LISTS indices)
        split_entry_name("${${prefix}_entry_${index}_${j}_name}" names rest)
        string(REPLACE "," ";" name_list "${names}")
        list(APPEND words ${name_list})
        restore_markers(rest)
        if(rest MATCHES ":{([^}]*)}")
          string(REPLACE "," " " choices "${CMAKE_MATCH_1}")
          foreach(name IN LISTS name_list)
            list(APPEND values "${name}=${choices}")
          endforeach()
        endif()
      endforeach()
    endif()
    math(EXPR index "${index} + 1")
  endforeach()
  set(${words_out} "${words}" PARENT_SCOPE)
  set(${values_out} "${values}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${OUT_DIR}/man1" "${OUT_DIR}/roff" "${OUT_DIR}/completion")
file(MAKE_DIRECTORY "${OUT_DIR}/man1" "${OUT_DIR}/roff" "${OUT_DIR}/completion")

help_lines(top_lines)
parse_help(top "" "${top_lines}")
set(subcommands "")
set(index 0)
foreach(section IN LISTS top_sections)
  if(section STREQUAL "Subcommands")
    entry_indices(top ${index} indices)
    foreach(j IN LISTS indices)
      list(APPEND subcommands "${top_entry_${index}_${j}_name}")
    endforeach()
  endif()
  math(EXPR index "${index} + 1")
endforeach()
if(NOT subcommands)
  message(FATAL_ERROR "generate_cli_docs: `rgbdtrack --help` lists no subcommands")
endif()

set(sub_pages "")
foreach(sub IN LISTS subcommands)
  list(APPEND sub_pages "rgbdtrack-${sub}")
endforeach()
write_man_page("rgbdtrack" top "${sub_pages}")
completion_words(top top_words top_values)

# The completion: subcommand first, then that subcommand's options, the
# choices of an option with a fixed set, files (bash's default) for anything
# else.
set(cases "")
set(value_cases "")
foreach(sub IN LISTS subcommands)
  help_lines(lines ${sub})
  parse_help(sub ${sub} "${lines}")
  write_man_page("rgbdtrack ${sub}" sub "rgbdtrack")
  completion_words(sub words values)
  list(JOIN words " " words)
  string(APPEND cases "    ${sub}) words=\"${words}\" ;;\n")
  foreach(value IN LISTS values)
    string(REGEX MATCH "^([^=]+)=(.*)$" _ "${value}")
    set(reply "mapfile -t COMPREPLY < <(compgen -W \"${CMAKE_MATCH_2}\" -- \"$cur\")")
    string(APPEND value_cases "    ${sub}:${CMAKE_MATCH_1}) ${reply}; return ;;\n")
  endforeach()
endforeach()
list(JOIN subcommands " " subcommand_words)
list(JOIN subcommands "|" subcommand_pattern)
list(JOIN top_words " " top_words)

file(WRITE "${OUT_DIR}/completion/rgbdtrack" "\
# bash completion for rgbdtrack ${VERSION}; generated from its --help by
# packaging/generate_cli_docs.cmake.
_rgbdtrack() {
  local cur=\${COMP_WORDS[COMP_CWORD]} prev=\${COMP_WORDS[COMP_CWORD-1]}
  local sub='' words i
  for ((i = 1; i < COMP_CWORD; i++)); do
    case \${COMP_WORDS[i]} in
      ${subcommand_pattern}) sub=\${COMP_WORDS[i]}; break ;;
    esac
  done
  case \$sub:\$prev in
${value_cases}  esac
  case \$sub in
    '') words=\"${subcommand_words} ${top_words}\" ;;
${cases}  esac
  if [[ -z \$sub || \$cur == -* ]]; then
    mapfile -t COMPREPLY < <(compgen -W \"\$words\" -- \"\$cur\")
  else
    COMPREPLY=()  # a value or a path: bash's file names (complete -o default)
  fi
}
complete -o default -F _rgbdtrack rgbdtrack
")
list(LENGTH subcommands count)
message(STATUS "generate_cli_docs: rgbdtrack.1 and ${count} subcommand pages, bash completion")
