# The live view (issue 11, item 4): a Foxglove WebSocket server
# (foxglove.websocket.v1, over websocketpp and standalone asio from Debian)
# that also serves the page in page/ and its JSON API, fed by a replay of an
# MCAP recording or by a run in progress.

find_package(Threads REQUIRED)
find_path(HEXSWARM_WEBSOCKETPP_INCLUDE websocketpp/server.hpp)
find_path(HEXSWARM_ASIO_INCLUDE asio.hpp)
if(NOT HEXSWARM_WEBSOCKETPP_INCLUDE OR NOT HEXSWARM_ASIO_INCLUDE)
  message(FATAL_ERROR "the live view needs websocketpp and standalone asio "
                      "(Debian: libwebsocketpp-dev libasio-dev; deploy/install_deps.sh)")
endif()

# The page, compiled in: a header of byte arrays, written again at build time
# whenever one of these files changes.
set(_page_files
  index.html
  view.css
  js/main.js
  js/canvas.js
  js/foxglove_ws.js
  js/api.js
  js/decode.js
  js/state.js
  js/draw_map.js
  js/draw_curve.js
  js/panels.js
  js/scrubber.js
)
set(_page_dir ${CMAKE_CURRENT_SOURCE_DIR}/page)
set(_page_header ${CMAKE_CURRENT_BINARY_DIR}/generated/view_page_data.h)
list(TRANSFORM _page_files PREPEND ${_page_dir}/ OUTPUT_VARIABLE _page_paths)
add_custom_command(
  OUTPUT ${_page_header}
  COMMAND ${CMAKE_COMMAND} -DPAGE_DIR=${_page_dir} -DOUTPUT=${_page_header}
          "-DFILES=${_page_files}" -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake
  DEPENDS ${_page_paths} ${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake
  COMMENT "Embedding the view's page"
  VERBATIM)

add_library(hexswarm_view
  ws_protocol.cc
  frame_queue.cc
  client_registry.cc
  http_types.cc
  foxglove_server.cc
  world_history.cc
  view_api.cc
  page_assets.cc
  ${_page_header}
  replay_source.cc
  live_feed.cc
  serve_view.cc
)
add_library(hexswarm::view ALIAS hexswarm_view)
target_include_directories(hexswarm_view
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_include_directories(hexswarm_view SYSTEM PRIVATE
  ${HEXSWARM_WEBSOCKETPP_INCLUDE} ${HEXSWARM_ASIO_INCLUDE})
target_compile_definitions(hexswarm_view PRIVATE ASIO_STANDALONE)
target_link_libraries(hexswarm_view
  PUBLIC hexswarm::core
  PRIVATE hexswarm::mcap hexswarm::foxglove nlohmann_json::nlohmann_json Threads::Threads
          hexswarm::warnings)

# Serves a recording (the `ground_world view` command will take its place).
add_executable(hexswarm_view_serve serve_main.cc)
target_link_libraries(hexswarm_view_serve PRIVATE
  hexswarm::view hexswarm::mcap hexswarm::app CLI11::CLI11
  hexswarm::warnings)
