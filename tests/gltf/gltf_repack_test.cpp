// What the loader repacks so that a written file passes the Khronos validator (gltf_repack.h),
// on the mannequin given the faults real files carry: weights that do not sum to 1 (CesiumMan,
// RobotExpressive, Soldier), inverse bind matrices on a strided view (Soldier), an image that was
// a data: URI (CesiumMan). The file-level proof is Gltf.KhronosValidatorFindsNoError on the
// corpus fixtures; here each repair is checked against the values it must keep.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "runtime/gltf/gltf_accessor.h"
#include "runtime/gltf/gltf_character.h"
#include "runtime/gltf/gltf_repack.h"
#include "runtime/gltf/mannequin.h"
#include "tests/gltf/gltf_fixtures.h"

namespace holostep::runtime::gltf {
namespace {

TEST(GltfRepack, WeightsAreRenormalisedToTheValidatorsSum) {
  tinygltf::Model m = make_mannequin();
  const int weights = m.meshes[0].primitives[0].attributes.at("WEIGHTS_0");
  std::vector<float> w;
  ASSERT_EQ(read_floats(m, weights, 4, &w), "");
  std::vector<float> scaled = w;
  for (std::size_t i = 0; i < scaled.size(); ++i) scaled[i] *= i % 8 < 4 ? 0.7f : 1.0f;
  test::set_floats(m, weights, scaled);
  RepackReport r;
  repack_for_validator(m, &r);
  EXPECT_EQ(r.renormalised_vertices, static_cast<int>(w.size() / 8 + (w.size() % 8 != 0)));
  std::vector<float> got;
  ASSERT_EQ(read_floats(m, weights, 4, &got), "");
  for (std::size_t v = 0; v < got.size() / 4; ++v) {
    float sum = 0.0f;  // as the validator sums: float32, in order
    int used = 0;
    for (int k = 0; k < 4; ++k) {
      const float x = got[4 * v + static_cast<std::size_t>(k)];
      if (x != 0.0f) {
        sum += x;
        ++used;
      }
      // The proportions stay (the mannequin is rigid: one weight of 1 per vertex).
      EXPECT_NEAR(x, w[4 * v + static_cast<std::size_t>(k)], 1e-6f);
    }
    EXPECT_LE(std::abs(sum - 1.0f), 2e-7f * static_cast<float>(used)) << v;
  }
  // A second pass finds nothing to do.
  RepackReport again;
  repack_for_validator(m, &again);
  EXPECT_EQ(again.renormalised_vertices, 0);
}

TEST(GltfRepack, StridedInverseBindMatricesGetAPackedCopy) {
  tinygltf::Model m = make_mannequin();
  const int ibm = m.skins[0].inverseBindMatrices;
  std::vector<float> before;
  ASSERT_EQ(read_floats(m, ibm, 16, &before), "");
  // The same matrices on a view with 16 bytes of padding between them.
  std::vector<unsigned char> strided(before.size() / 16 * 80, 0xAB);
  for (std::size_t k = 0; k < before.size() / 16; ++k) {
    std::memcpy(strided.data() + 80 * k, before.data() + 16 * k, 64);
  }
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = m.buffers[0].data.size();
  view.byteLength = strided.size();
  view.byteStride = 80;
  m.buffers[0].data.insert(m.buffers[0].data.end(), strided.begin(), strided.end());
  m.bufferViews.push_back(view);
  m.accessors[static_cast<std::size_t>(ibm)].bufferView =
      static_cast<int>(m.bufferViews.size()) - 1;
  m.accessors[static_cast<std::size_t>(ibm)].byteOffset = 0;
  const LoadResult r = load_character_model(std::move(m), "strided", {});
  ASSERT_TRUE(r.file) << r.error;
  const tinygltf::Model& out = r.file->model;
  const tinygltf::Accessor& a =
      out.accessors[static_cast<std::size_t>(out.skins[0].inverseBindMatrices)];
  EXPECT_EQ(out.bufferViews[static_cast<std::size_t>(a.bufferView)].byteStride, 0u);
  std::vector<float> after;
  ASSERT_EQ(read_floats(out, out.skins[0].inverseBindMatrices, 16, &after), "");
  EXPECT_EQ(after, before);
  bool noted = false;
  for (const std::string& n : r.file->notes) noted = noted || n.find("strided views") != n.npos;
  EXPECT_TRUE(noted);
}

TEST(GltfRepack, ADataUriImageIsEmbedded) {
  tinygltf::Model m = make_mannequin();
  tinygltf::Image im;  // as the loader keeps a data: URI image: its bytes, no uri, no view
  im.mimeType = "image/png";
  im.image = {0x89, 'P', 'N', 'G', 1, 2, 3};
  m.images.push_back(im);
  RepackReport r;
  repack_for_validator(m, &r);
  EXPECT_EQ(r.embedded_images, 1);
  const tinygltf::Image& out = m.images.back();
  ASSERT_GE(out.bufferView, 0);
  EXPECT_TRUE(out.image.empty());
  const tinygltf::BufferView& v = m.bufferViews[static_cast<std::size_t>(out.bufferView)];
  EXPECT_EQ(v.byteLength, 7u);
  EXPECT_EQ(m.buffers[0].data[v.byteOffset + 1], 'P');
}

}  // namespace
}  // namespace holostep::runtime::gltf
