# hal_lsp: the language server (hal lsp). JSON-RPC framing (transport),
# the editor's documents (documents), file URIs (uri), the checker's
# diagnostics as LSP diagnostics (publish), completion, hover, symbols and names (symbols), and the server.
add_library(hal_lsp
  completion.cpp
  documents.cpp
  hover.cpp
  publish.cpp
  server.cpp
  symbols.cpp
  transport.cpp
  uri.cpp)
target_link_libraries(hal_lsp PUBLIC hal_front_end hal_grammar nlohmann_json::nlohmann_json fmt::fmt)
