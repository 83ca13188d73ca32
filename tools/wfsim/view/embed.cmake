# Turns the viewer page into a C++ header at build time: cmake -DIN=page.html -DOUT=x.hpp -P this
file(READ "${IN}" page)
string(FIND "${page}" ")wfsimpage\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${IN} contains the raw string's closing delimiter")
endif()
file(WRITE "${OUT}.tmp" "#pragma once\n// Generated from tools/wfsim/view/viewer.html by embed.cmake; do not edit.\n"
  "namespace wfsim::cli {\ninline constexpr const char kViewerPage[] = R\"wfsimpage(${page})wfsimpage\";\n}\n")
file(RENAME "${OUT}.tmp" "${OUT}")
