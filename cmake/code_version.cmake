# Run at every build (target pcrit_version in CMakeLists.txt): writes OUT from IN with
#   PCRIT_GIT_VERSION  git describe --always --dirty (or "unknown" outside a git checkout)
#   PCRIT_SOURCE_HASH  SHA-256 (first 12 hex digits) of every source file under solver/ and
#                      apps/, in sorted order, names included. Not calibration/: it depends on
#                      solver/ and never the other way, so it cannot change a run; what it feeds a
#                      sweep (the first pressure) is in the cache key itself. A calibration change
#                      then leaves a sweep of many hours resumable by main's binary.
# The source hash is part of every cache key (kCodeVersion), so a rebuilt solver never reuses
# results of older code — also between two uncommitted ("-dirty") states, and without
# re-running cmake. configure_file leaves OUT untouched when nothing changed, so nothing
# recompiles then.
execute_process(COMMAND git describe --always --dirty --abbrev=12
  WORKING_DIRECTORY ${SRC} OUTPUT_VARIABLE PCRIT_GIT_VERSION
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT PCRIT_GIT_VERSION)
  set(PCRIT_GIT_VERSION "unknown")
endif()
file(GLOB_RECURSE sources RELATIVE ${SRC}
  ${SRC}/solver/*.cpp ${SRC}/solver/*.hpp ${SRC}/solver/*.in
  ${SRC}/apps/*.cpp ${SRC}/apps/*.hpp)
list(SORT sources)
set(all "")
foreach(f IN LISTS sources)
  file(SHA256 ${SRC}/${f} h)
  string(APPEND all "${f} ${h}\n")
endforeach()
string(SHA256 PCRIT_SOURCE_HASH "${all}")
string(SUBSTRING ${PCRIT_SOURCE_HASH} 0 12 PCRIT_SOURCE_HASH)
configure_file(${IN} ${OUT} @ONLY)
