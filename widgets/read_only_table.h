// The panels' tables: read-only rows, headers given, the last column stretched.
#pragma once

#include <QHeaderView>
#include <QStringList>
#include <QTableWidget>

namespace busboy {

inline QTableWidget* readOnlyTable(const QStringList& headers, const QString& tip,
                                   QWidget* parent) {
  auto* t = new QTableWidget(parent);
  t->setColumnCount(static_cast<int>(headers.size()));
  t->setHorizontalHeaderLabels(headers);
  t->verticalHeader()->setVisible(false);
  t->setEditTriggers(QAbstractItemView::NoEditTriggers);
  t->horizontalHeader()->setStretchLastSection(true);
  t->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  t->setToolTip(tip);
  return t;
}

}  // namespace busboy
