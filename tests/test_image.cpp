// Images: sRGB encoding and the file formats written by `renderlab render`.
#include "test_support.h"

#include <rlab/image/image.h>

#include <filesystem>
#include <fstream>

using namespace rlab;

TEST_CASE("sRGB: a half-covered pixel of linear value 1 resolves to 0.5 -> 188") {
  CHECK(encode_srgb8(0.5f) == 188);
  CHECK(encode_srgb8(0.0f) == 0);
  CHECK(encode_srgb8(1.0f) == 255);
  CHECK(encode_srgb8(2.0f) == 255);  // clamped
  for (int i = 0; i < 256; ++i) CHECK(encode_srgb8(srgb_to_linear(float(i) / 255.0f)) == i);
}

TEST_CASE("PFM and u32 round trip, row 0 at the top") {
  auto dir = test::temp_dir("image");
  DepthImage depth(3, 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x) depth.at(x, y) = float(10 * y + x) / 100.0f;
  REQUIRE(write_pfm((dir / "d.pfm").string(), depth));
  auto back = read_pfm((dir / "d.pfm").string());
  REQUIRE(back);
  CHECK(back->pixels == depth.pixels);
  // The file stores the bottom row first (PFM), so its first float is row 1's first pixel.
  std::ifstream in(dir / "d.pfm", std::ios::binary);
  std::string magic, scale;
  int w, h;
  in >> magic >> w >> h >> scale;
  in.get();
  float first;
  in.read(reinterpret_cast<char*>(&first), 4);
  CHECK(magic == "Pf");
  CHECK(scale == "-1.0");
  CHECK(first == depth.at(0, 1));

  IdImage ids(3, 2, 7u);
  ids.at(2, 0) = 0xFFFFFFFFu;
  REQUIRE(write_u32((dir / "ids.u32").string(), ids));
  CHECK(std::filesystem::file_size(dir / "ids.u32") == 3 * 2 * 4);
  auto ids_back = read_u32((dir / "ids.u32").string(), 3, 2);
  REQUIRE(ids_back);
  CHECK(ids_back->pixels == ids.pixels);
}

TEST_CASE("bad image files give one-line errors naming the file") {
  auto dir = test::temp_dir("image_bad");
  std::string path = (dir / "broken.pfm").string();
  std::ofstream(path) << "Pf\n100 100\n-1.0\nshort";
  auto r = read_pfm(path);
  REQUIRE(!r);
  CHECK(r.error().find("broken.pfm") != std::string::npos);
  CHECK(r.error().find("truncated") != std::string::npos);
  auto missing = read_image_linear((dir / "nope.png").string());
  REQUIRE(!missing);
  CHECK(missing.error().find("nope.png") != std::string::npos);
}

TEST_CASE("write_files_atomic writes all files or none") {
  auto dir = test::temp_dir("atomic");
  std::vector<FileContent> files = {{(dir / "a.bin").string(), Bytes{1, 2, 3}},
                                    {(dir / "missing_dir" / "b.bin").string(), Bytes{4}}};
  Status st = write_files_atomic(files);
  CHECK(!st);
  CHECK(!std::filesystem::exists(dir / "a.bin"));
  CHECK(!std::filesystem::exists(dir / "a.bin.tmp"));
  files.pop_back();
  CHECK(write_files_atomic(files));
  CHECK(std::filesystem::file_size(dir / "a.bin") == 3);
}
