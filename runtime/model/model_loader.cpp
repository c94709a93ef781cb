#include "runtime/model/model_loader.h"

#include <cstdio>
#include <memory>
#include <string>

#include "runtime/model/model_json_reader.h"

namespace holostep::runtime {

namespace detail {
// Generated at build time from runtime/model/default_model.json (runtime/CMakeLists.txt).
extern const unsigned char kDefaultModelJson[];
extern const unsigned long kDefaultModelJsonSize;
}  // namespace detail

namespace {

// Larger than any model the format's capacities allow with room to spare; a bigger file is not
// a model.
constexpr long kMaxModelBytes = 512L << 20;

}  // namespace

ModelResult<ModelPtr> load_model_buffer(std::string_view json, std::string_view name) {
  try {
    auto raw = read_model_json(json, name);
    if (!raw.ok()) return raw.error();
    return ModelBuilder{}.Build(std::move(raw.value()), std::string(name));
  } catch (const std::exception& e) {  // allocation failure
    return ModelError{std::string(name), "", std::string("cannot be loaded: ") + e.what()};
  } catch (...) {
    return ModelError{std::string(name), "", "cannot be loaded"};
  }
}

ModelResult<ModelPtr> load_model_file(const std::string& path) {
  try {
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
    if (f == nullptr) return ModelError{path, "", "cannot be opened"};
    if (std::fseek(f.get(), 0, SEEK_END) != 0) return ModelError{path, "", "cannot be read"};
    const long size = std::ftell(f.get());
    if (size < 0) return ModelError{path, "", "cannot be read (not a regular file?)"};
    if (size > kMaxModelBytes) return ModelError{path, "", "is larger than 512 MB"};
    std::rewind(f.get());
    std::string text(static_cast<std::size_t>(size), '\0');
    if (size > 0 && std::fread(text.data(), 1, text.size(), f.get()) != text.size()) {
      return ModelError{path, "", "cannot be read"};
    }
    if (text.empty()) return ModelError{path, "", "is empty"};
    return load_model_buffer(text, path);
  } catch (const std::exception& e) {
    return ModelError{path, "", std::string("cannot be loaded: ") + e.what()};
  } catch (...) {
    return ModelError{path, "", "cannot be loaded"};
  }
}

std::string_view default_model_json() {
  return {reinterpret_cast<const char*>(detail::kDefaultModelJson),
          static_cast<std::size_t>(detail::kDefaultModelJsonSize)};
}

ModelResult<ModelPtr> load_default_model() {
  static const ModelResult<ModelPtr> loaded =
      load_model_buffer(default_model_json(), "<default model>");
  return loaded;
}

}  // namespace holostep::runtime
