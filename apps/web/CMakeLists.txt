# The web module (Emscripten only; the top level adds this folder when EMSCRIPTEN): the session
# of module/web_session.h with its embind interface, linked as shadelab.js + shadelab.wasm, or
# with SHADELAB_WEB_THREADS as shadelab-threads.js + .wasm, whose renderer runs on a pool of Web
# Workers (pthreads). scripts/build_web.sh configures one build folder for each. Both are
# classic scripts defining createShadelab(options) -> Promise<Module>, loaded with
# importScripts() in the page's worker and with require() in node (docs/web.md).
option(SHADELAB_WEB_THREADS "Web module: build shadelab-threads.js with pthreads" OFF)

# Every object of the module is compiled alike, with C++ exceptions caught (a C++ Error becomes
# the JavaScript Error the page shows): WebAssembly exceptions in the single-threaded module;
# Emscripten's JavaScript-based ones in the threaded module, because Emscripten 3.1.6 with
# -pthread links -fwasm-exceptions code so that no catch matches (the exception reaches
# JavaScript as a WebAssembly.Exception). The threaded build adds shared memory and atomics.
if(SHADELAB_WEB_THREADS)
  set(SHADELAB_WEB_FLAGS -fexceptions -pthread)
else()
  set(SHADELAB_WEB_FLAGS -fwasm-exceptions)
endif()
target_compile_options(shadelab_lib PUBLIC ${SHADELAB_WEB_FLAGS})
target_link_options(shadelab_lib PUBLIC ${SHADELAB_WEB_FLAGS})

if(SHADELAB_WEB_THREADS)
  set(SHADELAB_WEB_NAME shadelab-threads)
else()
  set(SHADELAB_WEB_NAME shadelab)
endif()

# The viewer's orbit camera has no window code; the session moves the page's camera with it.
add_executable(shadelab_web module/web_session.cpp module/bindings.cpp
  ${PROJECT_SOURCE_DIR}/src/shadelab/viewer/orbit_camera.cpp
  # The lecture's exercises, their score and the link conversion (docs/web/lecture.md). The
  # score has no PNG code; named here, it is in the module whichever image/ files the web
  # library takes (an object file wins over the same one in a static library).
  module/lecture_bindings.cpp ${PROJECT_SOURCE_DIR}/src/shadelab/image/image_score.cpp)
# In the build folder's top (build/wasm/shadelab.js), where scripts/build_web.sh takes it from.
set_target_properties(shadelab_web PROPERTIES OUTPUT_NAME ${SHADELAB_WEB_NAME} SUFFIX ".js"
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_include_directories(shadelab_web PRIVATE ${PROJECT_SOURCE_DIR}/apps)
target_compile_options(shadelab_web PRIVATE ${SHADELAB_WARNINGS})
target_link_libraries(shadelab_web PRIVATE shadelab_lib)
target_link_options(shadelab_web PRIVATE
  --bind
  -sMODULARIZE=1
  -sEXPORT_NAME=createShadelab
  -sENVIRONMENT=web,worker,node
  -sALLOW_MEMORY_GROWTH=1
  -sINITIAL_MEMORY=64MB
  # The page writes its meshes and scene files into the module's file system.
  -sFORCE_FILESYSTEM=1
  -sEXPORTED_RUNTIME_METHODS=FS)
if(SHADELAB_WEB_THREADS)
  # Workers made before the first frame, one per core the browser reports (at most 8, and 4
  # where it reports none, as node 20 does): the renderer's threads start without waiting for
  # the event loop, which a worker busy rendering never returns to.
  target_link_options(shadelab_web PRIVATE
    "-sPTHREAD_POOL_SIZE=(typeof navigator!=='undefined'&&navigator.hardwareConcurrency?Math.min(navigator.hardwareConcurrency,8):4)"
    -sPTHREAD_POOL_SIZE_STRICT=0)
endif()
