#include "mesh_library.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <mutex>
#include <osg/Geometry>

#include "headless_gl.h"

namespace busboy {
namespace {

constexpr unsigned kPostProcessing = aiProcess_Triangulate | aiProcess_GenSmoothNormals |
                                     aiProcess_JoinIdenticalVertices |
                                     aiProcess_PreTransformVertices;

void configure(Assimp::Importer& importer) {
  // Smooth only across gentle bends: a box's edges keep their faces' own normals.
  importer.SetPropertyFloat(AI_CONFIG_PP_GSN_MAX_SMOOTHING_ANGLE, 60.0f);
  // A Collada file's geometry stays in its own coordinates, as RViz and Gazebo show it: assimp
  // would turn a Z_UP file to Y_UP (a quarter turn about x), which the URDF's visual origins do
  // not expect. Its <unit meter="..."/> still scales it to metres. STL and OBJ load as they are.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
}

// The scene's triangles as OSG geometry; `name` says where they came from in messages.
osg::ref_ptr<osg::Geode> toGeode(const aiScene* scene, const Assimp::Importer& importer,
                                 const std::string& name) {
  if (!scene || !scene->mRootNode) {
    throw TwinError(name + ": cannot read the mesh: " + importer.GetErrorString());
  }
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    if (mesh->mNumFaces == 0) continue;
    osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
    osg::ref_ptr<osg::Vec3Array> normals = new osg::Vec3Array;
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      vertices->push_back({mesh->mVertices[v].x, mesh->mVertices[v].y, mesh->mVertices[v].z});
      if (mesh->mNormals)
        normals->push_back({mesh->mNormals[v].x, mesh->mNormals[v].y, mesh->mNormals[v].z});
    }
    osg::ref_ptr<osg::DrawElementsUInt> triangles = new osg::DrawElementsUInt(GL_TRIANGLES);
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      if (mesh->mFaces[f].mNumIndices != 3) continue;
      for (unsigned k = 0; k < 3; ++k) triangles->push_back(mesh->mFaces[f].mIndices[k]);
    }
    osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
    geometry->setVertexArray(vertices);
    if (!normals->empty()) geometry->setNormalArray(normals, osg::Array::BIND_PER_VERTEX);
    geometry->addPrimitiveSet(triangles);
    geometry->setUseVertexBufferObjects(true);
    geode->addDrawable(geometry);
  }
  if (geode->getNumDrawables() == 0) throw TwinError(name + ": the mesh holds no triangles");
  return geode;
}

// Every assimp read of the process: `read` is the importer's ReadFile or ReadFileFromMemory.
// assimp 5.2's importers share process-wide state: two threads reading meshes at once (the twin
// view's renderer and the engine's camera rig both build a cell scene when the console starts)
// race on it, as ThreadSanitizer showed, so reads take turns; a mesh is read once per library
// and then served from its cache.
template <typename Read>
osg::ref_ptr<osg::Geode> importMesh(const std::string& name, const Read& read) {
  static std::mutex assimp_lock;
  const std::lock_guard lock(assimp_lock);
  Assimp::Importer importer;
  configure(importer);
  return toGeode(read(importer), importer, name);
}

}  // namespace

osg::ref_ptr<osg::Geode> MeshLibrary::load(const std::filesystem::path& file) {
  if (const auto it = cache_.find(file); it != cache_.end()) return it->second;
  if (!std::filesystem::is_regular_file(file))
    throw TwinError(file.string() + ": mesh file not found");
  osg::ref_ptr<osg::Geode> geode = importMesh(file.string(), [&](Assimp::Importer& importer) {
    return importer.ReadFile(file.string(), kPostProcessing);
  });
  cache_[file] = geode;
  return geode;
}

osg::ref_ptr<osg::Geode> MeshLibrary::loadText(const std::string& key, const std::string& text,
                                               const char* extension) {
  if (const auto it = made_.find(key); it != made_.end()) return it->second;
  osg::ref_ptr<osg::Geode> geode = importMesh(key, [&](Assimp::Importer& importer) {
    return importer.ReadFileFromMemory(text.data(), text.size(), kPostProcessing, extension);
  });
  made_[key] = geode;
  return geode;
}

}  // namespace busboy
