// Text between the run log's std::string world and Qt's SQL layer (QString and QVariant), in one
// place for every file of the run log. Internal to runlog/.
#pragma once

#include <QString>
#include <QVariant>
#include <string>

namespace busboy::runlog_detail {

inline QString qtText(const std::string& s) { return QString::fromStdString(s); }
inline std::string qtText(const QVariant& v) { return v.toString().toStdString(); }

}  // namespace busboy::runlog_detail
