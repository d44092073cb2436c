#include "pcsd/core/error.hpp"
#include "pcsd/core/io.hpp"
#include "support/files.hpp"
#include "support/shapes.hpp"

#include <catch2/catch.hpp>

#include <cstring>
#include <filesystem>

using namespace pcsd;
using Catch::Contains;

namespace {

Cloud sample_cloud(bool normals) {
  Cloud c;
  c.points = test::sphere(50, 1.0, 3);
  if (normals)
    for (const auto& p : c.points) c.normals.push_back(p.normalized());
  c.points[0] = Vec3(1e-300, -123456.789, 0.1);  // extreme but finite values survive double formats
  return c;
}

std::string error_reading(const std::string& path) {
  try {
    io::read_cloud(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

std::string be_float(float f) {
  unsigned char b[4];
  std::memcpy(b, &f, 4);
  return {static_cast<char>(b[3]), static_cast<char>(b[2]), static_cast<char>(b[1]), static_cast<char>(b[0])};
}

}  // namespace

TEST_CASE("PLY round trips in every encoding", "[io]") {
  test::TempDir dir;
  for (bool normals : {false, true})
    for (auto enc : {io::PlyEncoding::ascii, io::PlyEncoding::binary_little_endian, io::PlyEncoding::binary_big_endian})
      for (bool as_float : {false, true}) {
        const Cloud c = sample_cloud(normals);
        const std::string path = dir.file("c.ply");
        io::write_cloud(path, c, {enc, as_float});
        const Cloud back = io::read_cloud(path);
        REQUIRE(back.size() == c.size());
        CHECK(back.has_normals() == normals);
        for (std::size_t i = 0; i < c.size(); ++i) {
          if (as_float) {
            for (int d = 0; d < 3; ++d)
              CHECK(back.points[i][d] == static_cast<double>(static_cast<float>(c.points[i][d])));
          } else {
            CHECK(back.points[i] == c.points[i]);  // bit-exact, ASCII included (shortest round-trip text)
          }
        }
      }
}

TEST_CASE("XYZ and OFF round trips", "[io]") {
  test::TempDir dir;
  for (bool normals : {false, true}) {
    const Cloud c = sample_cloud(normals);
    io::write_cloud(dir.file("c.xyz"), c);
    const Cloud back = io::read_cloud(dir.file("c.xyz"));
    REQUIRE(back.size() == c.size());
    CHECK(back.has_normals() == normals);
    CHECK(back.points == c.points);
  }
  const Cloud c = sample_cloud(false);
  io::write_cloud(dir.file("c.off"), c);
  CHECK(io::read_cloud(dir.file("c.off")).points == c.points);
}

TEST_CASE("a hand-made big-endian float PLY with skipped and list properties", "[io]") {
  test::TempDir dir;
  std::string bytes =
      "ply\r\nformat binary_big_endian 1.0\r\ncomment made by hand\r\nelement vertex 2\r\n"
      "property uchar flag\r\nproperty float x\r\nproperty float y\r\nproperty float z\r\n"
      "property list uchar int extra\r\nelement face 1\r\nproperty list uchar int vertex_indices\r\nend_header\r\n";
  auto be_int = [](std::int32_t v) {
    return std::string{static_cast<char>((v >> 24) & 0xff), static_cast<char>((v >> 16) & 0xff),
                       static_cast<char>((v >> 8) & 0xff), static_cast<char>(v & 0xff)};
  };
  bytes += '\x07' + be_float(1.0f) + be_float(-2.5f) + be_float(0.125f) + std::string(1, '\x01') + be_int(99);
  bytes += '\x00' + be_float(3.0f) + be_float(4.0f) + be_float(5.0f) + std::string(1, '\x00');
  bytes += std::string(1, '\x03') + be_int(0) + be_int(1) + be_int(0);
  test::write_bytes(dir.file("be.ply"), bytes);
  const Cloud c = io::read_cloud(dir.file("be.ply"));
  REQUIRE(c.size() == 2);
  CHECK(c.points[0] == Vec3(1.0, -2.5, 0.125));
  CHECK(c.points[1] == Vec3(3.0, 4.0, 5.0));
  CHECK_FALSE(c.has_normals());
  const Mesh m = io::read_mesh(dir.file("be.ply"));
  CHECK(m.triangles.size() == 1);
}

TEST_CASE("OFF variants: comments, counts on the header line, colours, polygons", "[io]") {
  test::TempDir dir;
  test::write_bytes(dir.file("a.off"),
                    "# a comment\nCOFF 4 2 0\n0 0 0 255 0 0 255\n1 0 0 255 0 0 255 # trailing\n\n1 1 0 1 1 1 1\n"
                    "0 1 0 1 1 1 1\n4 0 1 2 3\n3 0 2 3 255 0 0\n");
  const Mesh m = io::read_mesh(dir.file("a.off"));
  CHECK(m.vertices.size() == 4);
  CHECK(m.triangles.size() == 3);  // the quad becomes two triangles
  test::write_bytes(dir.file("n.off"), "NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n");
  const Cloud n = io::read_cloud(dir.file("n.off"));
  REQUIRE(n.has_normals());
  CHECK(n.normals[2] == Vec3(0, 0, 1));
}

TEST_CASE("malformed files give an InputError with file and position", "[io]") {
  test::TempDir dir;
  auto put = [&](const std::string& name, const std::string& bytes) {
    test::write_bytes(dir.file(name), bytes);
    return dir.file(name);
  };
  const std::string header = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty double x\n"
                             "property double y\nproperty double z\nend_header\n";
  std::string body(3 * 3 * 8, '\0');

  CHECK_THAT(error_reading(dir.file("missing.ply")), Contains("missing.ply") && Contains("cannot open"));
  CHECK_THAT(error_reading(put("empty.xyz", "")), Contains("empty.xyz") && Contains("empty file"));
  std::filesystem::create_directory(dir.file("folder.ply"));
  CHECK_THAT(error_reading(dir.file("folder.ply")), Contains("is a directory"));
  CHECK_THAT(error_reading(put("x.stl", "solid")), Contains("unknown file extension '.stl'"));
  CHECK_THAT(error_reading(put("magic.ply", "plx\n")), Contains("magic.ply:1") && Contains("not a PLY file"));
  CHECK_THAT(error_reading(put("noend.ply", "ply\nformat ascii 1.0\nelement vertex 1\n")), Contains("end_header"));
  CHECK_THAT(error_reading(put("badprop.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n")),
             Contains("badprop.ply:4") && Contains("unknown property type 'quad'"));
  CHECK_THAT(error_reading(put("noz.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n1 2\n")),
             Contains("lacks x, y or z"));
  CHECK_THAT(error_reading(put("listx.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty list uchar float x\n"
                                            "property float y\nproperty float z\nend_header\n1 1 2 3\n")),
             Contains("'x' is a list property"));
  CHECK_THAT(error_reading(put("trunc.ply", header + body.substr(0, 50))),
             Contains("trunc.ply:3") && Contains("truncated binary body") && Contains("declares 3 items"));
  const std::string face_header = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty double x\n"
                                  "property double y\nproperty double z\nelement face 1\n"
                                  "property list uchar int vertex_indices\nend_header\n";
  CHECK_THAT(error_reading(put("trunc_face.ply", face_header + body + std::string("\x03\x00\x00\x00\x00", 5))),
             Contains("trunc_face.ply: byte " + std::to_string(face_header.size() + body.size() + 5)) &&
                 Contains("truncated binary body") && Contains("element 'face' item 1 of 1"));
  CHECK_THAT(error_reading(put("count.ply", "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\n"
                                            "property float y\nproperty float z\nend_header\n1 2 3\n4 5 6\n")),
             Contains("count.ply") && Contains("5 items"));
  CHECK_THAT(error_reading(put("huge.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 999999999999\n"
                                           "property float x\nproperty float y\nproperty float z\nend_header\n")),
             Contains("huge.ply:3") && Contains("declares 999999999999 items"));
  CHECK_THAT(error_reading(put("nan.ply", "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n"
                                          "property float y\nproperty float z\nend_header\n1 2 3\nnan 5 6\n")),
             Contains("nan.ply:9") && Contains("non-finite"));
  CHECK_THAT(error_reading(put("word.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                                           "property float y\nproperty float z\nend_header\n1 two 3\n")),
             Contains("word.ply:8") && Contains("'two' is not a number"));
  CHECK_THAT(error_reading(put("g.xyz", "0 0 0\n1 1 1\n1 hello 2\n")), Contains("g.xyz:3") && Contains("'hello' is not a number"));
  CHECK_THAT(error_reading(put("cols.xyz", "0 0 0\n1 1 1 1\n")), Contains("cols.xyz:2") && Contains("expected 3 numbers"));
  CHECK_THAT(error_reading(put("four.xyz", "0 0 0 0\n")), Contains("four.xyz:1") && Contains("3 (x y z) or 6"));
  CHECK_THAT(error_reading(put("inf.xyz", "0 0 0\ninf 1 1\n")), Contains("inf.xyz:2") && Contains("non-finite"));
  CHECK_THAT(error_reading(put("comments.xyz", "# nothing here\n\n")), Contains("no points"));
  CHECK_THAT(error_reading(put("short.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n")), Contains("short.off") && Contains("vertex 3 of 3"));
  CHECK_THAT(error_reading(put("face.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n")),
             Contains("face.off:6") && Contains("bad vertex index '7'"));
  CHECK_THAT(error_reading(put("hdr.off", "OFX\n")), Contains("not an OFF file"));
  CHECK_THROWS_WITH(io::read_mesh(put("cloud.xyz", "0 0 0\n")), Contains("has no faces"));
  // Found by fuzz_ply: a second vertex element (without the first's normals) once left normals for only
  // some points; repeated elements and format lines are refused.
  CHECK_THAT(error_reading(put("twice.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                                            "property float z\nproperty float nx\nproperty float ny\nproperty float nz\n"
                                            "element vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
                                            "end_header\n0 0 0 0 0 1\n1 1 1\n2 2 2\n")),
             Contains("twice.ply:10") && Contains("element 'vertex' declared again (first on line 3)"));
  CHECK_THAT(error_reading(put("format2.ply", "ply\nformat ascii 1.0\nformat binary_big_endian 1.0\nend_header\n")),
             Contains("format2.ply:3") && Contains("a second 'format' line"));
  // Also from fuzz_ply: an element with no properties and a huge count is read at once, not item by item.
  const std::string empty_element = "ply\nformat ascii 1.0\nelement camera 900000000000000000\nelement vertex 1\n"
                                    "property float x\nproperty float y\nproperty float z\nend_header\n1 2 3\n";
  CHECK(io::read_cloud(put("empty_element.ply", empty_element)).points.at(0) == Vec3(1, 2, 3));
  CHECK_THAT(error_reading(std::string(PCSD_SOURCE_DIR) + "/tests/fuzz/crashes/ply-element-without-properties.ply"),
             Contains("ply-element-without-properties.ply"));
  CHECK_THAT(error_reading(std::string(PCSD_SOURCE_DIR) + "/tests/fuzz/crashes/ply-two-vertex-elements.ply"),
             Contains("a second 'format' line"));
  CHECK_THAT(error_reading(std::string(PCSD_SOURCE_DIR) + "/tests/fuzz/crashes/off-face-count-overflow.off"),
             Contains("expected 'n i1 … in'"));
  CHECK_THAT(error_reading(std::string(PCSD_SOURCE_DIR) + "/tests/fuzz/crashes/ply-float-index-out-of-range.ply"),
             Contains("bad vertex index 1.0"));
}

TEST_CASE("writes are atomic: a failed write leaves no file", "[io]") {
  test::TempDir dir;
  const Cloud c = sample_cloud(false);
  CHECK_THROWS_WITH(io::write_cloud(dir.file("nope/out.ply"), c), Contains("does not exist"));
  CHECK_FALSE(std::filesystem::exists(dir.file("nope")));
  CHECK_THROWS_WITH(io::write_cloud(dir.file("out.stl"), c), Contains("unknown file extension"));
  io::write_cloud(dir.file("out.ply"), c);
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) files += (void(e), 1);
  CHECK(files == 1);  // no temporary left behind
}

TEST_CASE("the CGAL sample files read as documented", "[io][data]") {
  const Mesh fandisk = io::read_mesh(test::data_file("meshes/fandisk.off"));
  CHECK(fandisk.vertices.size() == 6475);
  CHECK(fandisk.triangles.size() == 12946);
  CHECK(BoundingBox::of(fandisk.vertices).largest_side() == Approx(1.0).epsilon(1e-3));
  CHECK(io::read_mesh(test::data_file("meshes/dino.off")).vertices.size() == 3916);  // COFF with colours
  const Cloud oni = io::read_cloud(test::data_file("points_3/oni.ply"));           // binary LE with normals
  CHECK(oni.size() == 1435);
  CHECK(oni.has_normals());
  const Cloud kitten = io::read_cloud(test::data_file("points_3/kitten.xyz"));  // 6 columns
  CHECK(kitten.size() == 5210);
  CHECK(kitten.has_normals());
}
