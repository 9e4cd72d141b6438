// Meshes loaded with assimp into OpenSceneGraph geometry: each file read once for the process,
// each library with geometry of its own.
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include <osg/Geode>
#include <osg/ref_ptr>

namespace busboy {

class MeshLibrary {
 public:
  MeshLibrary() = default;
  MeshLibrary(const MeshLibrary&) = delete;
  MeshLibrary& operator=(const MeshLibrary&) = delete;
  MeshLibrary(MeshLibrary&&) = default;
  MeshLibrary& operator=(MeshLibrary&&) = default;
  ~MeshLibrary() = default;

  // The mesh as a shared node (share it under several transforms); throws TwinError naming the
  // file when it is missing, unreadable or holds no triangles.
  osg::ref_ptr<osg::Geode> load(const std::filesystem::path& file);
  // A mesh made in memory (`text`, in the format `extension` names, e.g. "obj"), read and smoothed
  // exactly as a file is, and kept under `key`: a second call with the same key returns the first
  // mesh. Throws TwinError naming `key` when the text holds no triangles.
  osg::ref_ptr<osg::Geode> loadText(const std::string& key, const std::string& text,
                                    const char* extension);

 private:
  std::map<std::filesystem::path, osg::ref_ptr<osg::Geode>> cache_;
  std::map<std::string, osg::ref_ptr<osg::Geode>> made_;
};

}  // namespace busboy
