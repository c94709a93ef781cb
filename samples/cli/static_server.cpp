#include "samples/cli/static_server.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

namespace holostep::cli {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxRequestBytes = 8192;  // a request line and headers; no bodies
// An idle or stalled connection is closed after this. Long: a browser opens connections ahead
// of need and sends a request on one many seconds later (a page still loading its modules on a
// busy machine); closing it first makes that request fail.
constexpr int kTimeoutS = 60;
constexpr int kMaxConnections = 64;  // beyond it a connection is refused (503)
constexpr int kStopGraceMs = 2000;   // on SIGINT / SIGTERM, for responses being sent
constexpr int kLingerS = 1;          // after a response, for the client to close first
constexpr std::size_t kChunkBytes = std::size_t{64} * 1024;

std::atomic<bool> g_stop{false};
std::atomic<int> g_active{0};

void on_signal(int /*signal*/) { g_stop = true; }

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

bool send_all(int fd, const char* data, std::size_t n) {
  while (n > 0) {
    const ssize_t sent = ::send(fd, data, n, MSG_NOSIGNAL);
    if (sent <= 0) {
      if (sent < 0 && errno == EINTR) continue;
      return false;
    }
    data += sent;
    n -= static_cast<std::size_t>(sent);
  }
  return true;
}

void send_status(int fd, int code, const char* reason, bool head = false) {
  const std::string body = std::to_string(code) + " " + reason + "\n";
  std::string response = "HTTP/1.1 " + std::to_string(code) + " " + reason +
                         "\r\nContent-Type: text/plain; charset=utf-8\r\nContent-Length: " +
                         std::to_string(body.size()) + "\r\nConnection: close\r\n";
  if (code == 405) response += "Allow: GET, HEAD\r\n";
  response += "\r\n";
  if (!head) response += body;
  send_all(fd, response.data(), response.size());
}

// Reads the request head (up to the blank line), within the limits.
bool read_head(int fd, std::string& head) {
  char buf[1024];
  while (head.find("\r\n\r\n") == std::string::npos && head.find("\n\n") == std::string::npos) {
    if (head.size() > kMaxRequestBytes) return false;
    const ssize_t got = ::recv(fd, buf, sizeof buf, 0);
    if (got <= 0) {
      if (got < 0 && errno == EINTR) continue;
      return false;
    }
    head.append(buf, static_cast<std::size_t>(got));
  }
  return true;
}

// Closes after the response without a reset: the write side first (the client reads the whole
// response and its end), then whatever the client still sends is read and dropped until it
// closes or a second passes. Closing a socket with unread bytes sends a reset, and a browser may
// then drop a response it already holds.
void linger_close(int fd) {
  ::shutdown(fd, SHUT_WR);
  timeval tv{kLingerS, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  char buf[4096];
  for (std::size_t drained = 0; drained < kMaxRequestBytes * 8;) {
    const ssize_t got = ::recv(fd, buf, sizeof buf, 0);
    if (got <= 0) break;
    drained += static_cast<std::size_t>(got);
  }
  ::close(fd);
}

void handle(int fd, const std::string& root) {
  timeval tv{kTimeoutS, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  ::setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
  std::string head;
  if (!read_head(fd, head)) {
    if (!head.empty()) send_status(fd, 400, "Bad Request");
    return;
  }
  const std::size_t line_end = head.find_first_of("\r\n");
  const std::string line = head.substr(0, line_end);
  const std::size_t sp1 = line.find(' ');
  const std::size_t sp2 = sp1 == std::string::npos ? sp1 : line.find(' ', sp1 + 1);
  if (sp2 == std::string::npos || line.compare(sp2 + 1, 5, "HTTP/") != 0) {
    send_status(fd, 400, "Bad Request");
    return;
  }
  const std::string method = line.substr(0, sp1);
  const std::string target = line.substr(sp1 + 1, sp2 - sp1 - 1);
  const bool is_head = method == "HEAD";
  if (method != "GET" && !is_head) {
    send_status(fd, 405, "Method Not Allowed");
    return;
  }
  const std::string path = resolve_request(root, target);
  if (path.empty()) {
    send_status(fd, 404, "Not Found", is_head);
    return;
  }
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (!in || ec) {
    send_status(fd, 404, "Not Found", is_head);
    return;
  }
  const std::string response = "HTTP/1.1 200 OK\r\nContent-Type: " + mime_type_of(path) +
                               "\r\nContent-Length: " + std::to_string(size) +
                               "\r\nX-Content-Type-Options: nosniff\r\nCache-Control: no-store"
                               "\r\nConnection: close\r\n\r\n";
  if (!send_all(fd, response.data(), response.size()) || is_head) return;
  std::string chunk(kChunkBytes, '\0');
  while (in) {
    in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
    const auto got = static_cast<std::size_t>(in.gcount());
    if (got == 0 || !send_all(fd, chunk.data(), got)) break;
  }
}

}  // namespace

std::string mime_type_of(const std::string& file_name) {
  static const std::pair<const char*, const char*> kTypes[] = {
      {".html", "text/html; charset=utf-8"},
      {".js", "text/javascript; charset=utf-8"},
      {".mjs", "text/javascript; charset=utf-8"},
      {".css", "text/css; charset=utf-8"},
      {".json", "application/json"},
      {".wasm", "application/wasm"},
      {".glb", "model/gltf-binary"},
      {".gltf", "model/gltf+json"},
      {".png", "image/png"},
      {".svg", "image/svg+xml"},
      {".txt", "text/plain; charset=utf-8"},
      {".csv", "text/csv; charset=utf-8"},
  };
  const std::string ext = fs::path(file_name).extension().string();
  for (const auto& [e, type] : kTypes) {
    if (ext == e) return type;
  }
  return "application/octet-stream";
}

std::string resolve_request(const std::string& root, const std::string& target) {
  if (target.empty() || target[0] != '/') return "";  // origin form only: no "http://host/..."
  std::string raw = target.substr(0, target.find_first_of("?#"));
  std::string decoded;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (raw[i] == '%') {
      const int hi = i + 2 < raw.size() ? hex_value(raw[i + 1]) : -1;
      const int lo = i + 2 < raw.size() ? hex_value(raw[i + 2]) : -1;
      if (hi < 0 || lo < 0) return "";
      decoded += static_cast<char>(hi * 16 + lo);
      i += 2;
    } else {
      decoded += raw[i];
    }
  }
  // Segment by segment: no "..", no "." games, no hidden files, no NUL or backslash.
  fs::path rel;
  std::size_t start = 1;
  while (start <= decoded.size()) {
    const std::size_t end = std::min(decoded.find('/', start), decoded.size());
    const std::string seg = decoded.substr(start, end - start);
    start = end + 1;
    if (seg.empty()) continue;
    if (seg[0] == '.' || seg.find('\0') != std::string::npos ||
        seg.find('\\') != std::string::npos) {
      return "";
    }
    rel /= seg;
  }
  fs::path path = fs::path(root) / rel;
  std::error_code ec;
  if (fs::is_directory(path, ec)) path /= "index.html";
  // The real file must still lie below the root (a symbolic link may point anywhere).
  const fs::path real = fs::canonical(path, ec);
  if (ec || !fs::is_regular_file(real, ec)) return "";
  std::string r = real.string();
  if (r.size() <= root.size() || r.compare(0, root.size(), root) != 0 || r[root.size()] != '/') {
    return "";
  }
  return r;
}

ServeResult serve_folder(const std::string& folder, int port,
                         const std::function<void(const std::string& url)>& on_listening) {
  ServeResult result;
  std::error_code ec;
  const std::string root = fs::canonical(folder, ec).string();
  if (ec || !fs::is_directory(root)) {
    result.error = folder + ": not a folder to serve";
    return result;
  }
  const int listener = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (listener < 0) {
    result.error = std::string("cannot open a socket: ") + std::strerror(errno);
    return result;
  }
  const int yes = 1;
  ::setsockopt(listener, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);  // never reachable from another machine
  if (::bind(listener, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
      ::listen(listener, 64) != 0) {
    result.error = "cannot listen on 127.0.0.1:" + std::to_string(port) + ": " +
                   std::strerror(errno) + " (choose another --port, or 0 for any free one)";
    ::close(listener);
    return result;
  }
  socklen_t len = sizeof addr;
  ::getsockname(listener, reinterpret_cast<sockaddr*>(&addr), &len);
  g_stop = false;
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  struct sigaction old_int {
  }, old_term{};
  ::sigaction(SIGINT, &action, &old_int);
  ::sigaction(SIGTERM, &action, &old_term);
  on_listening("http://127.0.0.1:" + std::to_string(ntohs(addr.sin_port)) + "/");

  while (!g_stop) {
    pollfd p{listener, POLLIN, 0};
    if (::poll(&p, 1, 200) <= 0) continue;  // wakes up to see a stop request
    const int fd = ::accept4(listener, nullptr, nullptr, SOCK_CLOEXEC);
    if (fd < 0) continue;
    if (g_active.load() >= kMaxConnections) {
      send_status(fd, 503, "Service Unavailable");
      ::shutdown(fd, SHUT_WR);
      ::close(fd);
      continue;
    }
    ++g_active;
    std::thread([fd, root] {
      handle(fd, root);
      linger_close(fd);
      --g_active;
    }).detach();
  }
  ::close(listener);
  // A response being sent gets a moment to finish; idle connections end with the process.
  for (int waited = 0; g_active.load() > 0 && waited < kStopGraceMs / 50; ++waited) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ::sigaction(SIGINT, &old_int, nullptr);
  ::sigaction(SIGTERM, &old_term, nullptr);
  result.ok = true;
  return result;
}

}  // namespace holostep::cli
