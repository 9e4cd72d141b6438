#include "mesh_library.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <memory>
#include <mutex>
#include <osg/Geometry>
#include <vector>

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

// One mesh's triangles as assimp read them, before they become OSG geometry: plain arrays that
// any thread may read, so one read serves every library of the process.
struct ParsedPart {
  std::vector<osg::Vec3> vertices;  // in the file's frame; metres (Collada scaled by its <unit>)
  std::vector<osg::Vec3> normals;   // one per vertex, or none
  std::vector<unsigned> triangles;  // three vertex indices each
};
using ParsedMesh = std::vector<ParsedPart>;

// `name` says where the triangles came from in messages.
std::shared_ptr<const ParsedMesh> parse(const aiScene* scene, const Assimp::Importer& importer,
                                        const std::string& name) {
  if (!scene || !scene->mRootNode) {
    throw TwinError(name + ": cannot read the mesh: " + importer.GetErrorString());
  }
  auto parsed = std::make_shared<ParsedMesh>();
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    ParsedPart part;
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      if (mesh->mFaces[f].mNumIndices != 3) continue;
      for (unsigned k = 0; k < 3; ++k) part.triangles.push_back(mesh->mFaces[f].mIndices[k]);
    }
    if (part.triangles.empty()) continue;
    part.vertices.reserve(mesh->mNumVertices);
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      part.vertices.emplace_back(mesh->mVertices[v].x, mesh->mVertices[v].y, mesh->mVertices[v].z);
      if (mesh->mNormals)
        part.normals.emplace_back(mesh->mNormals[v].x, mesh->mNormals[v].y, mesh->mNormals[v].z);
    }
    parsed->push_back(std::move(part));
  }
  if (parsed->empty()) throw TwinError(name + ": the mesh holds no triangles");
  return parsed;
}

// Geometry of a library's own: OSG nodes keep per-context GL state and are drawn by one
// renderer's thread, so libraries share the parsed arrays, never the nodes.
osg::ref_ptr<osg::Geode> toGeode(const ParsedMesh& mesh) {
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  for (const ParsedPart& part : mesh) {
    osg::ref_ptr<osg::Vec3Array> vertices =
        new osg::Vec3Array(part.vertices.begin(), part.vertices.end());
    osg::ref_ptr<osg::DrawElementsUInt> triangles =
        new osg::DrawElementsUInt(GL_TRIANGLES, part.triangles.begin(), part.triangles.end());
    osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
    geometry->setVertexArray(vertices);
    if (!part.normals.empty()) {
      geometry->setNormalArray(new osg::Vec3Array(part.normals.begin(), part.normals.end()),
                               osg::Array::BIND_PER_VERTEX);
    }
    geometry->addPrimitiveSet(triangles);
    geometry->setUseVertexBufferObjects(true);
    geode->addDrawable(geometry);
  }
  return geode;
}

// Every assimp read of the process goes through here, once per mesh: `key` names the mesh and
// what it was read from (a file's path, size and time, or a made mesh's text), `read` is the
// importer's ReadFile or ReadFileFromMemory.
// - assimp 5.2's importers share process-wide state: two threads reading meshes at once (the
//   twin view's renderer and the engine's camera rig both build a cell scene when the console
//   starts) race on it, as ThreadSanitizer showed, so reads take turns.
// - Each read of an OBJ file allocates and clears a buffer of many megabytes whatever the
//   file's size (assimp's IOStreamBuffer, 16 MiB), so a file is read once for the process, not
//   once per library: those reads were about a third of a console test's processor time under
//   ThreadSanitizer, which checks every byte of that clearing.
template <typename Read>
std::shared_ptr<const ParsedMesh> importMesh(const std::string& key, const std::string& name,
                                             const Read& read) {
  static std::mutex lock;
  static std::map<std::string, std::shared_ptr<const ParsedMesh>> parsed;
  const std::lock_guard guard(lock);
  if (const auto it = parsed.find(key); it != parsed.end()) return it->second;
  Assimp::Importer importer;
  configure(importer);
  std::shared_ptr<const ParsedMesh> mesh = parse(read(importer), importer, name);
  parsed.emplace(key, mesh);
  return mesh;
}

// A file's key changes when the file does, so a mesh rewritten in place is read again.
std::string fileKey(const std::filesystem::path& file) {
  return file.string() + '\n' + std::to_string(std::filesystem::file_size(file)) + '\n' +
         std::to_string(std::filesystem::last_write_time(file).time_since_epoch().count());
}

}  // namespace

osg::ref_ptr<osg::Geode> MeshLibrary::load(const std::filesystem::path& file) {
  if (const auto it = cache_.find(file); it != cache_.end()) return it->second;
  if (!std::filesystem::is_regular_file(file))
    throw TwinError(file.string() + ": mesh file not found");
  const std::shared_ptr<const ParsedMesh> mesh =
      importMesh(fileKey(file), file.string(), [&](Assimp::Importer& importer) {
        return importer.ReadFile(file.string(), kPostProcessing);
      });
  osg::ref_ptr<osg::Geode> geode = toGeode(*mesh);
  cache_[file] = geode;
  return geode;
}

osg::ref_ptr<osg::Geode> MeshLibrary::loadText(const std::string& key, const std::string& text,
                                               const char* extension) {
  if (const auto it = made_.find(key); it != made_.end()) return it->second;
  const std::shared_ptr<const ParsedMesh> mesh = importMesh(
      std::string("made:") + extension + '\n' + text, key, [&](Assimp::Importer& importer) {
        return importer.ReadFileFromMemory(text.data(), text.size(), kPostProcessing, extension);
      });
  osg::ref_ptr<osg::Geode> geode = toGeode(*mesh);
  made_[key] = geode;
  return geode;
}

}  // namespace busboy
