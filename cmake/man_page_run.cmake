# Script half of the man page (cmake/Install.cmake): deixis(6) from the binary's own --help, with help2man.
#
# cmake -DDEIXIS=<binary> -DHELP2MAN=<help2man> -DINCLUDE=<static .h2m> -DSOURCE_DIR=<checkout> -DVERSION=<x.y.z>
#       -DOUT=<deixis.6> -P man_page_run.cmake
#
# help2man reads `deixis --help` (the version is the project's, without the commit); the COMMANDS section is every command's own --help
# (and each sub-command's whose help differs from its command's: level convert, sweep merge), verbatim.
# The page's date is the commit's (SOURCE_DATE_EPOCH), so the same commit makes the same page.
foreach(v DEIXIS HELP2MAN INCLUDE SOURCE_DIR VERSION OUT)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "${v} is not set")
  endif()
endforeach()

function(help_of out)
  execute_process(COMMAND ${DEIXIS} ${ARGN} --help RESULT_VARIABLE rc OUTPUT_VARIABLE text ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "deixis ${ARGN} --help exited ${rc}: ${err}")
  endif()
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

# Help text as a no-fill roff block: backslashes and hyphens escaped, no line read as a request.
function(roff_block text out)
  string(REPLACE "\\" "\\e" text "${text}")
  string(REPLACE "-" "\\-" text "${text}")
  string(REGEX REPLACE "\n([.'])" "\n\\\\&\\1" text "\n${text}")
  string(REGEX REPLACE "^\n" "" text "${text}")
  string(REGEX REPLACE "\n+$" "" text "${text}")
  set(${out} ".RS 4\n.nf\n${text}\n.fi\n.RE\n" PARENT_SCOPE)
endfunction()

help_of(top)
string(REGEX MATCH "\ncommands:\n(  [^\n]*\n)+" listing "${top}")
string(REGEX MATCHALL "\n  [a-z]+ +[^\n]*" entries "${listing}")
set(commands "")
foreach(entry IN LISTS entries)
  if(NOT entry MATCHES "launcher only")  # test, bench: the source checkout's launcher, not the binary
    string(REGEX MATCH "^\n  ([a-z]+)" _ "${entry}")
    list(APPEND commands ${CMAKE_MATCH_1})
  endif()
endforeach()
if(commands STREQUAL "")
  message(FATAL_ERROR "no commands found in deixis --help:\n${top}")
endif()

set(section "[COMMANDS]\n")
foreach(command IN LISTS commands)
  help_of(help ${command})
  roff_block("${help}" block)
  string(APPEND section ".SS \"deixis ${command}\"\n${block}")
  string(REGEX MATCHALL "deixis ${command} [a-z]+" named "${help}")
  list(REMOVE_DUPLICATES named)
  foreach(name IN LISTS named)
    string(REGEX REPLACE "^deixis ${command} " "" sub "${name}")
    help_of(subhelp ${command} ${sub})
    if(NOT subhelp STREQUAL help)
      roff_block("${subhelp}" block)
      string(APPEND section ".SS \"deixis ${command} ${sub}\"\n${block}")
    endif()
  endforeach()
endforeach()

file(READ ${INCLUDE} static)
file(WRITE ${OUT}.h2m "${static}${section}")
execute_process(COMMAND git -C ${SOURCE_DIR} log -1 --format=%ct RESULT_VARIABLE rc OUTPUT_VARIABLE epoch
                ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
if(rc EQUAL 0 AND epoch MATCHES "^[0-9]+$")
  set(ENV{SOURCE_DATE_EPOCH} ${epoch})
endif()
execute_process(COMMAND ${HELP2MAN} --no-info --section 6 --manual "Games" --version-string "deixis ${VERSION}"
                        --include ${OUT}.h2m --output ${OUT}.tmp ${DEIXIS}
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "help2man failed (${rc}): ${err}")
endif()
# The build tree's binary lists the launcher's commands too; the installed one does not.
file(READ ${OUT}.tmp page)
string(REGEX REPLACE "\\.TP\n(test|bench)\n[^\n]*launcher only[^\n]*\n" "" page "${page}")
file(WRITE ${OUT} "${page}")
file(REMOVE ${OUT}.tmp ${OUT}.h2m)
