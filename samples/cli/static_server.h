// A small static file server for a preview folder (`holostep preview --serve`): GET and HEAD on
// 127.0.0.1 only, files below the folder only (no "..", no symbolic link leading out, no hidden
// files), the MIME types a browser needs for the page (text/javascript for ES modules,
// application/wasm for streaming compilation, model/gltf-binary). One thread per connection,
// up to 64 at a time, each closed after a minute idle, so an idle connection the browser opened
// ahead of need blocks nothing.
#pragma once

#include <functional>
#include <string>

namespace holostep::cli {

// The Content-Type sent for a file name ("application/octet-stream" when unknown).
std::string mime_type_of(const std::string& file_name);

// The file a request target names below `root` (an absolute, canonical folder), or "" when it
// is refused (outside the folder, hidden, malformed, not a regular file). `target` is the raw
// request target ("/js/main.js?x=1"); percent-escapes are decoded, "/" gives index.html.
std::string resolve_request(const std::string& root, const std::string& target);

struct ServeResult {
  bool ok = false;
  std::string error;  // "cannot bind 127.0.0.1:8000: Address already in use"
};

// Serves `root` on 127.0.0.1:port (0: a free port the kernel picks). `on_listening` gets the
// URL once the socket listens. Returns when SIGINT or SIGTERM arrives (or on a setup error).
ServeResult serve_folder(const std::string& root, int port,
                         const std::function<void(const std::string& url)>& on_listening);

}  // namespace holostep::cli
