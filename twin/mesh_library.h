// Meshes loaded with assimp into OpenSceneGraph geometry, each file once.
#pragma once

#include <filesystem>
#include <map>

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

 private:
  std::map<std::filesystem::path, osg::ref_ptr<osg::Geode>> cache_;
};

}  // namespace busboy
