#include "charuco_texture.h"

#include <cstring>
#include <utility>

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Image>
#include <osg/MatrixTransform>
#include <osg/Texture2D>

#include "cell_scene.h"

namespace busboy {

osg::ref_ptr<osg::Node> makeCharucoBoardNode(const CharucoBoardSpec& board, int pixels_per_square) {
  const BoardImage board_image = renderCharucoBoard(board, pixels_per_square / board.square_length);

  // Image rows in memory order: row 0, the board's y = 0, becomes texture t = 0.
  osg::ref_ptr<osg::Image> image = new osg::Image;
  image->allocateImage(board_image.width, board_image.height, 1, GL_LUMINANCE, GL_UNSIGNED_BYTE, 1);
  std::memcpy(image->data(), board_image.grey.data(), board_image.grey.size());
  osg::ref_ptr<osg::Texture2D> texture = new osg::Texture2D(image);
  // Scaled to a power of two the squares would be resampled off their pixel edges.
  texture->setResizeNonPowerOfTwoHint(false);
  texture->setFilter(osg::Texture::MIN_FILTER, osg::Texture::LINEAR_MIPMAP_LINEAR);
  texture->setFilter(osg::Texture::MAG_FILTER, osg::Texture::LINEAR);
  texture->setWrap(osg::Texture::WRAP_S, osg::Texture::CLAMP_TO_EDGE);
  texture->setWrap(osg::Texture::WRAP_T, osg::Texture::CLAMP_TO_EDGE);

  // The quad in the board frame, texture coordinates proportional to board x and y.
  const auto w = static_cast<float>(board_image.width / board_image.pixels_per_metre);
  const auto h = static_cast<float>(board_image.height / board_image.pixels_per_metre);
  osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
  osg::ref_ptr<osg::Vec2Array> uv = new osg::Vec2Array;
  for (const auto& [s, t] : {std::pair{0.0f, 0.0f}, {1.0f, 0.0f}, {1.0f, 1.0f}, {0.0f, 1.0f}}) {
    vertices->push_back(osg::Vec3(s * w, t * h, 0.0f));
    uv->push_back(osg::Vec2(s, t));
  }
  osg::ref_ptr<osg::Vec4Array> white = new osg::Vec4Array;
  white->push_back(osg::Vec4(1.0f, 1.0f, 1.0f, 1.0f));
  osg::ref_ptr<osg::Geometry> quad = new osg::Geometry;
  quad->setVertexArray(vertices);
  quad->setTexCoordArray(0, uv, osg::Array::BIND_PER_VERTEX);
  quad->setColorArray(white, osg::Array::BIND_OVERALL);
  quad->addPrimitiveSet(new osg::DrawArrays(GL_TRIANGLE_FAN, 0, 4));
  osg::StateSet* state = quad->getOrCreateStateSet();
  state->setTextureAttributeAndModes(0, texture, osg::StateAttribute::ON);
  // Unlit: the printed black and white as they are, not shaded by the viewer's headlight.
  state->setMode(GL_LIGHTING, osg::StateAttribute::OFF | osg::StateAttribute::PROTECTED);
  state->setMode(GL_CULL_FACE, osg::StateAttribute::OFF);

  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(quad);
  Eigen::Isometry3d lifted = board.board_to_table;
  lifted.translation().z() += kBoardLift;
  osg::ref_ptr<osg::MatrixTransform> placed = new osg::MatrixTransform(toOsg(lifted));
  placed->setName("charuco_board");
  placed->addChild(geode);
  return placed;
}

}  // namespace busboy
