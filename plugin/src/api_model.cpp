// Stepping models: load (file, memory, built in), subjects, destroy.
#include <fstream>
#include <memory>
#include <string>
#include <string_view>

#include "holostep/holostep.h"
#include "plugin/src/arg_checks.h"
#include "runtime/model/model_loader.h"
#include "runtime/model/model_queries.h"
#include "runtime/model/stepping_model.h"

using namespace holostep::plugin;
namespace rt = holostep::runtime;

namespace {

void issue_model(const rt::ModelResult<rt::ModelPtr>& loaded, holostep_model** out) {
  if (!loaded.ok()) fail(HOLOSTEP_ERROR_BAD_DATA, loaded.error().message());
  auto object = std::make_shared<ModelObject>();
  object->model = loaded.value();
  issue<holostep_model>(std::move(object), out);
}

}  // namespace

int holostep_model_load_file(const char* path, holostep_model** out) noexcept {
  return guarded("holostep_model_load_file", [&] {
    require_pointer(path, "path");
    require_pointer(out, "out");
    // A file that cannot be opened is an I/O status; everything the loader refuses after that
    // is the content's.
    if (!std::ifstream(path, std::ios::binary)) {
      fail(HOLOSTEP_ERROR_IO, std::string(path) + ": cannot be opened");
    }
    issue_model(rt::load_model_file(path), out);
  });
}

int holostep_model_load_memory(const void* data, size_t size, const char* name,
                               holostep_model** out) noexcept {
  return guarded("holostep_model_load_memory", [&] {
    require_pointer(data, "data");
    require_pointer(out, "out");
    const std::string_view text(static_cast<const char*>(data), size);
    issue_model(rt::load_model_buffer(text, name == nullptr ? "<memory>" : name), out);
  });
}

int holostep_model_load_default(holostep_model** out) noexcept {
  return guarded("holostep_model_load_default", [&] {
    require_pointer(out, "out");
    issue_model(rt::load_default_model(), out);
  });
}

int holostep_model_subject_count(const holostep_model* model, int32_t* count) noexcept {
  return guarded("holostep_model_subject_count", [&] {
    const auto m = lookup(model, "model");
    require_pointer(count, "count");
    *count = m->model->subject_count();
  });
}

int holostep_model_find_subject(const holostep_model* model, const char* id,
                                int32_t* index) noexcept {
  return guarded("holostep_model_find_subject", [&] {
    const auto m = lookup(model, "model");
    require_pointer(id, "id");
    require_pointer(index, "index");
    const int i = rt::find_subject(*m->model, id);
    if (i == rt::kPopulation) {
      fail(HOLOSTEP_ERROR_NOT_FOUND, std::string("id: the model has no subject '") + id + "'");
    }
    *index = i;
  });
}

int holostep_model_destroy(holostep_model* model) noexcept {
  return guarded("holostep_model_destroy", [&] { release(model, "model"); });
}
