// A libFuzzer harness for one of libscene's readers (QMCRAD_FUZZ_FORMAT: obj, mtl, ply,
// off, stl, gltf, scene, and the photometric files ies and ldt). Each input is written to a file of its format and loaded as a
// user's file would be (load_scene: read, assemble, make the Scene), then validated (welding,
// topology; CGAL's self-intersection test left out, as it is slow on large random soups).
// A SceneError is the documented answer to a bad file; anything else that escapes, and
// any crash, hang, leak or undefined behaviour the sanitizers see, is a finding.
//   Built with clang: -DQMCRAD_FUZZ=ON (fuzz/CMakeLists.txt); with any compiler, replay.cpp
//   runs files through the same entry point.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include <unistd.h>

#include "qmcrad/scene/error.hpp"
#include "qmcrad/scene/import.hpp"
#include "qmcrad/scene/photometric.hpp"
#include "qmcrad/scene/validate.hpp"

namespace {

namespace fs = std::filesystem;

// This process's scratch directory (one per process: libFuzzer's workers are processes),
// removed when it exits.
struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("qmcrad-fuzz-" + std::to_string(::getpid()));
  Scratch() { fs::create_directories(dir); }
  ~Scratch() {
    std::error_code ignored;
    fs::remove_all(dir, ignored);
  }
};

const fs::path& scratch() {
  static const Scratch s;
  return s.dir;
}

void write(const fs::path& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// The file a format's input goes to, with what it needs beside it.
fs::path stage(std::string_view format, std::string_view data) {
  const fs::path& d = scratch();
  if (format == "mtl") {  // a fixed OBJ that uses the fuzzed library
    write(d / "m.obj", "mtllib m.mtl\nusemtl light\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nusemtl white\nf 1 3 2\n");
    write(d / "m.mtl", data);
    return d / "m.obj";
  }
  if (format == "scene") {  // a fuzzed scene file beside a small mesh it may name
    write(d / "tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    write(d / "scene.toml", data);
    return d / "scene.toml";
  }
  if (format == "gltf") {  // binary glTF when it says so, else the JSON form
    const fs::path p = d / (data.substr(0, 4) == "glTF" ? "in.glb" : "in.gltf");
    write(p, data);
    return p;
  }
  const fs::path p = d / ("in." + std::string(format));
  write(p, data);
  return p;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fs::path path = stage(QMCRAD_FUZZ_FORMAT, std::string_view(reinterpret_cast<const char*>(data), size));
  try {
    const std::string_view format = QMCRAD_FUZZ_FORMAT;
    if (format == "ies" || format == "ldt") {  // a luminaire's table, read and interpolated
      const qmcrad::scene::PhotometricTable t = qmcrad::scene::read_photometric(path.string());
      double sum = t.flux;
      for (double c = -30; c < 400; c += 37) sum += t.candela_at(c, 0.37 * (c + 30));
      if (!(sum >= 0)) std::abort();  // candela are >= 0: so is any interpolation of them
      return 0;
    }
    const qmcrad::scene::LoadedScene loaded = qmcrad::scene::load_scene(path.string());
    qmcrad::scene::ValidationOptions o;
    o.self_intersections = false;
    (void)qmcrad::scene::validate(loaded.scene, o);
  } catch (const qmcrad::scene::SceneError&) {
    // the documented refusal of a bad file
  }
  return 0;
}
