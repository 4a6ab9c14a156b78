// splintr-sim CLI: bad input exits 2 with one line; --help works; build-world + render write files.
#include <catch2/catch.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>

namespace fs = std::filesystem;

namespace {

struct Run {
  int code = -1;
  std::string out;  // stdout + stderr
};

Run Exec(const std::string& args) {
  const std::string cmd = std::string(SPLINTR_SIM_BIN) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  Run r;
  std::array<char, 4096> buf;
  while (fgets(buf.data(), buf.size(), p)) r.out += buf.data();
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

size_t Lines(const std::string& s) { return static_cast<size_t>(std::count(s.begin(), s.end(), '\n')); }

fs::path TempDir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("splintr_cli_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

}  // namespace

TEST_CASE("every splintr-sim command has --help", "[cli]") {
  for (const std::string sub : {"", "build-world ", "render ", "drive "}) {
    const Run r = Exec(sub + "--help");
    INFO(sub);
    CHECK(r.code == 0);
    CHECK_THAT(r.out, Catch::Contains("Usage"));
  }
}

TEST_CASE("malformed plan: exit 2, one line naming file and field", "[cli]") {
  const fs::path dir = TempDir("plan");
  std::ofstream(dir / "bad.yaml") << "name: bad\ncorridors:\n  - {name: a, points: [[0, 0]]}\n";
  const Run r = Exec("build-world " + (dir / "bad.yaml").string() + " -o " + (dir / "out").string());
  CHECK(r.code == 2);
  CHECK(Lines(r.out) == 1);
  CHECK_THAT(r.out, Catch::Contains("bad.yaml") && Catch::Contains("corridors[0]"));
  const Run missing = Exec("build-world " + (dir / "nope.yaml").string() + " -o " + (dir / "out").string());
  CHECK(missing.code == 2);
  CHECK(Lines(missing.out) == 1);
  fs::remove_all(dir);
}

TEST_CASE("malformed glTF and bad arguments: exit 2, one line", "[cli]") {
  const fs::path dir = TempDir("gltf");
  fs::create_directories(dir / "w");
  std::ofstream(dir / "w" / "world.gltf") << "{ not json";
  const Run r = Exec("render --world " + (dir / "w").string() + " --pose 0,0,0 --out " + (dir / "o").string());
  CHECK(r.code == 2);
  CHECK(Lines(r.out) == 1);
  CHECK_THAT(r.out, Catch::Contains("world.gltf"));
  const Run pose = Exec("render --world boyd_floor1 --pose 1,2 --out " + (dir / "o").string());
  CHECK(pose.code == 2);
  CHECK(Lines(pose.out) == 1);
  CHECK_THAT(pose.out, Catch::Contains("--pose"));
  const Run unknown = Exec("render --world boyd_floor1 --bogus");
  CHECK(unknown.code == 2);
  CHECK(Lines(unknown.out) == 1);
  fs::remove_all(dir);
}

TEST_CASE("render --place writes the four images", "[cli]") {
  const fs::path dir = TempDir("render");
  const Run r = Exec("render --world aliasing_corridor --place 3 --out " + dir.string());
  CHECK(r.code == 0);
  for (const char* f : {"rgb_hi.png", "rgb.png", "depth.png", "labels.png"}) {
    INFO(f);
    CHECK(fs::exists(dir / f));
    CHECK(fs::file_size(dir / f) > 100);
  }
  fs::remove_all(dir);
}

TEST_CASE("build-world: libpng's warnings about the photographs' ICC profiles stay off stderr", "[cli]") {
  // astronaut.png, chelsea.png and page.png carry ICC profiles libpng warns about
  // ("iCCP: known incorrect sRGB profile"); issue 14: stderr carries our lines only.
  const fs::path dir = TempDir("photo_stderr");
  std::ofstream(dir / "plan.yaml") << "name: photo_stderr\nseed: 1\nplace_spacing: 1.0\n"
                                      "materials:\n  wall: {kind: smooth, color: \"#d0d0d0\"}\n"
                                      "corridors:\n  - {name: hall, points: [[0, 0], [4, 0]], width: 2.0, height: 2.5,"
                                      " left: wall, right: wall, floor: wall, ceiling: wall}\n"
                                      "props:\n"
                                      "  - {kind: poster, corridor: hall, side: left, at: 1.0, name: p1, title: A,"
                                      " photo: astronaut, text: \"x\"}\n"
                                      "  - {kind: poster, corridor: hall, side: right, at: 2.5, name: p2, title: B,"
                                      " photo: chelsea, text: \"y\"}\n";
  const Run r = Exec("build-world " + (dir / "plan.yaml").string() + " -o " + (dir / "out").string() + " 2>" +
                     (dir / "stderr.txt").string() + " >/dev/null");
  CHECK(r.code == 0);
  std::ifstream in(dir / "stderr.txt");
  const std::string err((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(err.empty());
  CHECK(err.find("libpng") == std::string::npos);
  CHECK(fs::exists(dir / "out" / "world.bin"));
  fs::remove_all(dir);
}
