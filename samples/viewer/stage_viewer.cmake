# cmake -DSOURCE=samples/viewer -DDEST=build/share/holostep/viewer -P stage_viewer.cmake
#
# Stages the web preview: the page (page/) and the three.js module files it imports, copied from
# node_modules (npm ci, scripts/install-node-deps.sh). `holostep preview` copies DEST into each
# folder it writes. DEST/files.txt lists every file the page needs; when three.js is not
# installed its files are listed but absent, and `holostep preview` names them in its error.
cmake_minimum_required(VERSION 3.25)

# The three.js files the page imports (import map in page/index.html): the core, the loader and
# its helpers, the camera controls. A file missing here shows up as a failed request in the
# browser test.
set(three_files
    build/three.module.js
    build/three.core.js
    examples/jsm/loaders/GLTFLoader.js
    examples/jsm/utils/BufferGeometryUtils.js
    examples/jsm/utils/SkeletonUtils.js
    examples/jsm/controls/OrbitControls.js
    LICENSE
    package.json)

file(GLOB_RECURSE page_files RELATIVE ${SOURCE}/page ${SOURCE}/page/*)
list(SORT page_files)
set(listing "")
foreach(f IN LISTS page_files)
  configure_file(${SOURCE}/page/${f} ${DEST}/${f} COPYONLY)
  string(APPEND listing "${f}\n")
endforeach()

set(three_root ${SOURCE}/node_modules/three)
set(three_present TRUE)
foreach(f IN LISTS three_files)
  string(APPEND listing "three/${f}\n")
  if(EXISTS ${three_root}/${f})
    configure_file(${three_root}/${f} ${DEST}/three/${f} COPYONLY)
  else()
    set(three_present FALSE)
    file(REMOVE ${DEST}/three/${f})
  endif()
endforeach()
if(NOT three_present)
  message(WARNING "three.js is not installed in ${three_root}: run bash scripts/install-node-deps.sh "
                  "and build again (holostep preview refuses to run until then)")
else()
  # The lock file pins the version; a stale node_modules would give another page than tested.
  file(READ ${SOURCE}/package-lock.json lock)
  string(JSON locked GET "${lock}" packages node_modules/three version)
  file(READ ${three_root}/package.json installed_json)
  string(JSON installed GET "${installed_json}" version)
  if(NOT locked STREQUAL installed)
    message(WARNING "three.js ${installed} is installed but package-lock.json pins ${locked}: "
                    "run bash scripts/install-node-deps.sh")
  endif()
endif()

# Written only when it changes, so an up-to-date stage touches nothing.
set(list_file ${DEST}/files.txt)
if(EXISTS ${list_file})
  file(READ ${list_file} old_listing)
else()
  set(old_listing "")
endif()
if(NOT old_listing STREQUAL listing)
  file(WRITE ${list_file} "${listing}")
endif()
