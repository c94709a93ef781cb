// Appending typed data to a glTF document's single binary buffer (what a GLB carries), and
// folding a loaded document's buffers into that one buffer before writing.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <tiny_gltf.h>

namespace holostep::runtime::gltf {

// Appends `bytes` to buffer 0 (created if needed) as a new bufferView (4-byte aligned) and
// returns the view's index. `target` 0, or ARRAY_BUFFER / ELEMENT_ARRAY_BUFFER.
int append_view(tinygltf::Model& model, const void* bytes, std::size_t size, int target);
// A float accessor over a new view: `components` floats per element (type SCALAR/VEC3/VEC4/
// MAT4). With `bounds`, min and max are recorded (required for POSITION and animation input).
int append_float_accessor(tinygltf::Model& model, const std::vector<float>& values, int type,
                          int target, bool bounds);
// Moves every buffer's bytes into buffer 0 (no URI), rewriting the views; a .gltf loaded with
// external or data-URI buffers then writes as one self-contained GLB.
void merge_buffers(tinygltf::Model& model);
// Removes the accessors and bufferViews nothing references (what dropped clips leave behind)
// and repacks buffer 0 with the rest. Left alone when the document uses extensions (they may
// reference data this code does not know of). Call after merge_buffers().
void drop_unused_data(tinygltf::Model& model);

}  // namespace holostep::runtime::gltf
