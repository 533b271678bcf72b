// SPDX-License-Identifier: MIT
#include "meshdiff/mesh_io.h"

#include <sys/stat.h>

#include <cmath>
#include <filesystem>
#include <functional>

#include <gtest/gtest.h>

#include "meshdiff/errors.h"
#include "meshdiff/limits.h"
#include "meshdiff/reader.h"
#include "meshdiff/shapes.h"
#include "test_support.h"

using namespace meshdiff;
namespace fs = std::filesystem;

TEST(Gzip, RoundTripAndCorruption)
{
    std::string text;
    for (int i = 0; i < 100000; ++i) {
        text += std::to_string(i) + " ";
    }
    const std::string z = gzip(text);
    EXPECT_LT(z.size(), text.size());
    EXPECT_EQ(gunzip(z, "x.gz"), text);
    EXPECT_THROW(gunzip(z.substr(0, z.size() / 2), "half.gz"), IOError);
    std::string bad = z;
    bad[z.size() / 2] ^= 0x55;
    EXPECT_THROW(gunzip(bad, "bad.gz"), IOError);
    EXPECT_THROW(gunzip("not gzip at all", "plain.gz"), IOError);
}

TEST(AtomicWrite, ReplacesWholeAndLeavesNoTemporary)
{
    const fs::path dir = test::temp_dir();
    const fs::path p = dir / "out.txt";
    write_file_atomic(p, "first");
    write_file_atomic(p, "second");
    EXPECT_EQ(test::read_bytes(p), "second");
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
    EXPECT_THROW(write_file_atomic(dir / "no" / "such" / "dir.txt", "x"), IOError);
    write_file_atomic(dir / "c.txt.gz", "compressed");
    EXPECT_EQ(read_file(dir / "c.txt.gz"), "compressed");
}

TEST(LoadMesh, FilesUrisAndGzThroughTheRegistry)
{
    Registry reg;
    reg.load_directory(test::plugin_dir());
    const fs::path dir = test::temp_dir();
    const TriangleMesh cube = shapes::cube(1.0, 2);
    save_mesh(reg, cube, dir / "cube.off.gz");
    const TriangleMesh back = load_mesh(reg, (dir / "cube.off.gz").string());
    EXPECT_EQ(back.positions, cube.positions);
    EXPECT_EQ(back.faces, cube.faces);

    const TriangleMesh ico = load_mesh(reg, "gen:icosphere?subdivisions=2&radius=3");
    EXPECT_EQ(ico.n_faces(), 320u);
    EXPECT_NEAR(norm(ico.positions[5]), 3.0, 1e-12);
    EXPECT_THROW(load_mesh(reg, "gen:icosphere?subdivisions=99"), ParamError);
    EXPECT_THROW(load_mesh(reg, "gen:icosphere?nosuch=1"), ParamError);
    EXPECT_THROW(load_mesh(reg, "gen:icosphere?radius"), ParamError);
    EXPECT_THROW(load_mesh(reg, "gen:blob"), InvalidInputError);
    EXPECT_THROW(load_mesh(reg, (dir / "missing.off").string()), IOError);
    EXPECT_THROW(load_mesh(reg, dir.string()), IOError);
}

TEST(CheckMesh, NamesTheBadElement)
{
    TriangleMesh m = shapes::cube();
    EXPECT_NO_THROW(check_mesh(m, "c"));
    m.faces[3][1] = 99;
    try {
        check_mesh(m, "c.off");
        FAIL();
    } catch (const InvalidInputError& e) {
        EXPECT_STREQ(e.what(), "c.off: face 3 uses vertex 99, but there are 8 vertices");
    }
    m = shapes::cube();
    m.positions[2].y = std::nan("");
    EXPECT_THROW(check_mesh(m, "c"), InvalidInputError);
    EXPECT_THROW(check_mesh(TriangleMesh{}, "empty"), InvalidInputError);
    m = shapes::cube();
    m.normals.resize(3);
    EXPECT_THROW(check_mesh(m, "c"), InvalidInputError);
}

TEST(MeshFields, SizesAreChecked)
{
    TriangleMesh m = shapes::cube();
    m.set_vertex_field("a", std::vector<double>(8, 1.0));
    m.set_vertex_field("a", std::vector<double>(8, 2.0));  // replaces
    ASSERT_NE(m.vertex_field("a"), nullptr);
    EXPECT_EQ(m.vertex_field("a")->values[0], 2.0);
    EXPECT_EQ(m.vertex_fields.size(), 1u);
    EXPECT_THROW(m.set_vertex_field("b", std::vector<double>(7)), InvalidInputError);
    EXPECT_THROW(m.set_face_field("c", std::vector<double>(8)), InvalidInputError);
    EXPECT_EQ(m.vertex_field("zzz"), nullptr);
}

TEST(LoadMesh, MappedAndReadFilesGiveTheSameMesh)
{
    // Plain files are mapped, except whole-page sizes, empty files and .gz (read whole): every
    // path must give the mesh the bytes describe.
    Registry reg;
    reg.load_directory(test::plugin_dir());
    const fs::path dir = test::temp_dir();
    const std::string off = "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 1 3 2\n";
    for (std::size_t size :
         {off.size(), std::size_t{4095}, std::size_t{4096}, std::size_t{4097}, std::size_t{8192}}) {
        std::string bytes = off;
        if (size > off.size()) {
            bytes += std::string(size - off.size() - 1, '#') + "\n";
        }
        ASSERT_EQ(bytes.size(), size);
        const fs::path p = dir / ("pad" + std::to_string(size) + ".off");
        write_file_atomic(p, bytes);
        const TriangleMesh m = load_mesh(reg, p.string());
        EXPECT_EQ(m.n_vertices(), 4u) << size;
        ASSERT_EQ(m.n_faces(), 2u) << size;
        EXPECT_EQ(m.faces[1], (Face{1, 3, 2})) << size;
        EXPECT_EQ(m.positions[3], (Vec3{1, 1, 0})) << size;
    }
    write_file_atomic(dir / "empty.off", "");
    EXPECT_THROW(load_mesh(reg, (dir / "empty.off").string()), IOError);
}

TEST(CheckMesh, CoordinatesBeyondTheSupportedRangeAreRefused)
{
    // 1e39 is finite as a double but overflows the BVH's float boxes (it crashed in the binning).
    for (const double big : {1e39, -1e19, 1e300}) {
        TriangleMesh m = shapes::cube();
        m.positions[5].z = big;
        try {
            check_mesh(m, "far.off");
            ADD_FAILURE() << big;
        } catch (const InvalidInputError& e) {
            const std::string what = e.what();
            EXPECT_EQ(what.rfind("far.off: vertex 5: coordinate ", 0), 0u) << what;
            EXPECT_NE(what.find("beyond the supported range (|x| <= 1e+18)"), std::string::npos)
                << what;
        }
    }
    TriangleMesh tiny = shapes::cube(1e-300);
    try {
        check_mesh(tiny, "tiny.off");
        ADD_FAILURE();
    } catch (const InvalidInputError& e) {
        EXPECT_NE(std::string(e.what()).find("tiny.off: the bounding-box diagonal 1.73205e-300 "
                                             "(vertex "),
                  std::string::npos)
            << e.what();
    }
    // The edges of the range are accepted; an output mesh (no faces required) is not size-checked.
    EXPECT_NO_THROW(check_mesh(shapes::cube(1e18), "edge"));
    EXPECT_NO_THROW(check_mesh(shapes::cube(1e-18), "small"));
    EXPECT_NO_THROW(check_mesh(tiny, "out", false));
}

TEST(ReadFile, NonRegularFilesAreRefusedAtOnce)
{
    const fs::path dir = test::temp_dir();
    // A link to /dev/zero grew memory until the process was killed; a FIFO with no writer blocked.
    fs::create_symlink("/dev/zero", dir / "zero.off");
    ASSERT_EQ(::mkfifo((dir / "fifo.off").c_str(), 0600), 0);
    Registry reg;
    reg.load_directory(test::plugin_dir());
    for (const char* name : {"zero.off", "fifo.off"}) {
        const std::string path = (dir / name).string();
        try {
            load_mesh(reg, path);
            ADD_FAILURE() << name;
        } catch (const IOError& e) {
            const std::string what = e.what();
            EXPECT_NE(what.find(path + ": is a "), std::string::npos) << what;
            EXPECT_NE(what.find("not a regular file"), std::string::npos) << what;
        }
    }
}

TEST(ReadFile, FilesAboveTheInputLimitAreRefused)
{
    const fs::path dir = test::temp_dir();
    write_file_atomic(dir / "big.off", std::string(200000, '#'));
    write_file_atomic(dir / "bomb.off.gz", std::string(1 << 20, '#'));  // about 1 kB on disk
    set_max_input_bytes(100000);
    EXPECT_THROW(read_file(dir / "big.off"), IOError);
    auto message = [](const fs::path& p) {
        try {
            read_file(p);
        } catch (const IOError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    // The gzip trailer's size is above the limit: refused before inflating anything.
    EXPECT_NE(message(dir / "bomb.off.gz")
                  .find("gzip data inflates to 1048576 bytes or more, above the limit of 100000 "
                        "bytes (--max-input-bytes)"),
              std::string::npos)
        << message(dir / "bomb.off.gz");
    // A trailer that lies: the inflation itself stops at the limit.
    std::string lying = gzip(std::string(1 << 20, '#'));
    lying.replace(lying.size() - 4, 4, std::string(4, '\0'));
    write_file_atomic(dir / "lying.off", lying);
    fs::rename(dir / "lying.off", dir / "lying.off.gz");
    EXPECT_NE(message(dir / "lying.off.gz")
                  .find("inflates beyond byte 100000, the limit of 100000 bytes "
                        "(--max-input-bytes)"),
              std::string::npos)
        << message(dir / "lying.off.gz");
    set_max_input_bytes(0);
    EXPECT_EQ(read_file(dir / "bomb.off.gz").size(), std::size_t{1} << 20);
}

namespace {

//! `text` gzipped with its stream cut off halfway through what follows the first `keep` bytes.
std::string gz_cut_after(const std::string& text, std::size_t keep)
{
    const std::string z = gzip(text);
    const std::string z_head = gzip(text.substr(0, keep));
    return z.substr(0, std::max(z_head.size(), z.size() / 2));
}

}  // namespace

TEST(LoadMesh, AGzipFileStopsAtTheFirstBadTokenOfItsHead)
{
    Registry reg;
    reg.load_directory(test::plugin_dir());
    const fs::path dir = test::temp_dir();
    // A bomb: 16 MiB of zeros named .off.gz. The reader sees the first 64 KiB and refuses them;
    // nothing further is inflated. The stream is cut after its head, so reading on would have
    // failed with "truncated gzip data" instead of the reader's line.
    const std::string zeros(std::size_t{16} << 20, '\0');
    const fs::path bomb = dir / "bomb.off.gz";
    write_file_atomic(bomb.string() + ".tmp", gz_cut_after(zeros, 1 << 17));
    fs::rename(bomb.string() + ".tmp", bomb);
    std::string what = test::error_message<Error>([&] { load_mesh(reg, bomb.string()); });
    EXPECT_NE(what.find(bomb.string() + ":1: expected the vertex count"), std::string::npos)
        << what;
    // The same behind a valid first line: the zeros are 4 KiB of control bytes in a row.
    const fs::path bomb2 = dir / "bomb2.off.gz";
    write_file_atomic(bomb2.string() + ".tmp", gz_cut_after("OFF\n" + zeros, 1 << 17));
    fs::rename(bomb2.string() + ".tmp", bomb2);
    what = test::error_message<Error>([&] { load_mesh(reg, bomb2.string()); });
    EXPECT_NE(what.find(bomb2.string() + ":2: expected the vertex count"), std::string::npos)
        << what;

    // A bad token on line 4 of a long file: the same error as the whole file gives, found in the
    // head (the rest of the stream is cut, and never read).
    std::string text = "OFF\n3000 1 0\n0 0 0\nzero 1 0\n";
    for (int i = 0; i < 3000; ++i) {
        text += "1 2 3 # padding the file beyond the head's 64 KiB\n";
    }
    text += "3 0 1 2\n";
    write_file_atomic(dir / "plain.off", text);
    const std::string whole =
        test::error_message<Error>([&] { load_mesh(reg, (dir / "plain.off").string()); });
    ASSERT_NE(whole.find("plain.off:4: "), std::string::npos) << whole;
    const fs::path cut = dir / "cut.off.gz";
    write_file_atomic(cut.string() + ".tmp", gz_cut_after(text, 1 << 17));
    fs::rename(cut.string() + ".tmp", cut);
    what = test::error_message<Error>([&] { load_mesh(reg, cut.string()); });
    std::string expected = whole;
    expected.replace(whole.find((dir / "plain.off").string()), (dir / "plain.off").string().size(),
                     cut.string());
    EXPECT_EQ(what, expected);

    // A binary STL "bomb" whose header says 0 triangles.
    const fs::path stl = dir / "zeros.stl.gz";
    write_file_atomic(stl.string() + ".tmp", gz_cut_after(zeros, 1 << 17));
    fs::rename(stl.string() + ".tmp", stl);
    what = test::error_message<Error>([&] { load_mesh(reg, stl.string()); });
    EXPECT_NE(what.find("byte 80: no triangles"), std::string::npos) << what;
}

//! Every cut of `file` within its first 64 KiB (every `step` bytes, and at 64 KiB: what core
//! shows the reader) passes its reader's check_head, and the whole file gzipped loads the same
//! as plain.
void expect_heads_of_a_valid_file_pass(Registry& reg, const fs::path& file, std::size_t step)
{
    SCOPED_TRACE(file.string());
    const std::string bytes = test::read_bytes(file);
    const ComponentInfo& info = reg.reader_for(file.string());
    const Reader& reader = reg.reader(info);
    const ParamSet params = Registry::params_for(info, {});
    std::vector<std::size_t> cuts{std::size_t{1} << 16};
    for (std::size_t at = step; at < std::min<std::size_t>(bytes.size(), 1 << 16); at += step) {
        cuts.push_back(at);
    }
    for (const std::size_t at : cuts) {
        const ReadInput in{file.string(), std::string_view(bytes).substr(0, at)};
        EXPECT_NO_THROW(reader.check_head(in, bytes.size(), params)) << "cut at byte " << at;
    }
    const fs::path gz = test::temp_dir() / (file.filename().string() + ".gz");
    write_file_atomic(gz, bytes);
    const TriangleMesh plain = load_mesh(reg, file.string());
    const TriangleMesh zipped = load_mesh(reg, gz.string());
    EXPECT_EQ(zipped.positions, plain.positions);
    EXPECT_EQ(zipped.faces, plain.faces);
}

TEST(LoadMesh, GzipHeadChecksNeverRefuseAValidFile)
{
    Registry reg;
    reg.load_directory(test::plugin_dir());
    const fs::path dir = test::temp_dir();
    const TriangleMesh sphere = load_mesh(reg, "gen:sphere?slices=120&stacks=60");
    ParamOverrides ascii;
    ascii["writer.ply.format"] = "ascii";
    save_mesh(reg, sphere, dir / "s.off");
    save_mesh(reg, sphere, dir / "s.obj");
    save_mesh(reg, sphere, dir / "s.ply");
    save_mesh(reg, sphere, dir / "a.ply", ascii);
    for (const char* name : {"s.off", "s.obj", "s.ply", "a.ply"}) {
        expect_heads_of_a_valid_file_pass(reg, dir / name, 1021);
    }
    const fs::path data = test::shared_data_dir();
    if (data.empty()) {
        GTEST_SKIP()
            << "the shared meshes are absent (MESHDIFF_DATA): checked generated files only";
    }
    for (const char* name : {"Spider_binary.stl", "Wuson.wrl", "bird.iv", "armadillo.obj",
                             "bun_zipper.ply", "cow.off", "footbones.ply"}) {
        if (fs::exists(data / name)) {
            expect_heads_of_a_valid_file_pass(reg, data / name, 1021);
        }
    }
}
