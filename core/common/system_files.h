#pragma once
// Files heed reads from Debian packages, named in one place: where the package puts each one
// and which package that is, so that a missing file is reported with the package to install.
#include <filesystem>
#include <initializer_list>
#include <string>

namespace heed::core {

struct SystemFile {
  const char* path;     // where the Debian package installs it
  const char* package;  // the Debian package that ships it
};

// OpenCV's frontal-face cascades: Haar (the face verifier's default) and LBP.
inline constexpr SystemFile kHaarFaceCascade{
    "/usr/share/opencv4/haarcascades/haarcascade_frontalface_alt2.xml", "opencv-data"};
inline constexpr SystemFile kLbpFaceCascade{
    "/usr/share/opencv4/lbpcascades/lbpcascade_frontalface_improved.xml", "opencv-data"};
// Public-domain face photos (the synthetic scenes of heed-bench put them on people).
inline constexpr SystemFile kGraceHopperPhoto{
    "/usr/share/matplotlib/mpl-data/sample_data/grace_hopper.jpg", "python-matplotlib-data"};
inline constexpr SystemFile kAstronautPhoto{
    "/usr/lib/python3/dist-packages/skimage/data/astronaut.png", "python3-skimage"};
// fuzzylite's example rule bases (heed-bench fuzzy compares against them).
inline constexpr SystemFile kFuzzyliteExamples{"/usr/share/doc/fuzzylite/examples", "fuzzylite"};

// "PATH is missing (Debian package PACKAGE: sudo apt-get install PACKAGE)".
inline std::string missingFileMessage(const SystemFile& f) {
  const std::string pkg = f.package;
  return std::string(f.path) + " is missing (Debian package " + pkg + ": sudo apt-get install " +
         pkg + ")";
}

// The first of `files` that exists, else an empty string.
inline std::string firstExisting(std::initializer_list<SystemFile> files) {
  std::error_code ec;
  for (const SystemFile& f : files)
    if (std::filesystem::exists(f.path, ec)) return f.path;
  return {};
}

}  // namespace heed::core
