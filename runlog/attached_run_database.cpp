#include <atomic>

#include <QSqlQuery>
#include <QStringList>
#include <QVariant>

#include "run_log.h"

namespace busboy {
namespace {

// The columns `table` has in both the log's database and the attached `schema`, but `skip`.
QStringList sharedColumns(const RunDatabase& db, const QString& schema, const QString& table,
                          const QString& skip) {
  const auto columns = [&](const QString& of) {
    QSqlQuery q = db.query();
    q.prepare(QString("PRAGMA %1.table_info(%2)").arg(of, table));
    db.exec(q, "cannot read the columns of " + table.toStdString());
    QStringList names;
    while (q.next()) names << q.value(1).toString();
    return names;
  };
  const QStringList theirs = columns(schema);
  QStringList shared;
  for (const QString& c : columns("main")) {
    if (c != skip && theirs.contains(c)) shared << c;
  }
  return shared;
}

}  // namespace

AttachedRunDatabase::AttachedRunDatabase(RunLog& log, const std::filesystem::path& file)
    : log_(log) {
  static std::atomic<int> attached{0};
  schema_ = "attached" + std::to_string(++attached);
  QSqlQuery attach = log_.database().query();
  attach.prepare(QString("ATTACH DATABASE ? AS %1").arg(QString::fromStdString(schema_)));
  attach.addBindValue(QString::fromStdString(file.string()));
  log_.database().exec(attach, "cannot open " + file.string() + " to copy its runs");
}

AttachedRunDatabase::~AttachedRunDatabase() {
  QSqlQuery detach = log_.database().query();
  detach.exec(QString::fromStdString("DETACH DATABASE " + schema_));
}

std::int64_t AttachedRunDatabase::copyRun(std::int64_t run) {
  const RunDatabase& db = log_.database();
  const QString schema = QString::fromStdString(schema_);
  const QString runs = sharedColumns(db, schema, "runs", "id").join(", ");
  QSqlQuery q = db.query();
  q.prepare(
      QString("INSERT INTO main.runs (%1) SELECT %1 FROM %2.runs WHERE id = ?").arg(runs, schema));
  q.addBindValue(static_cast<qlonglong>(run));
  db.exec(q, "cannot copy run " + std::to_string(run));
  const qlonglong copy = q.lastInsertId().toLongLong();
  for (const QString table : {"actions", "events", "frames"}) {
    const QString columns = sharedColumns(db, schema, table, "run_id").join(", ");
    QSqlQuery rows = db.query();
    rows.prepare(
        QString("INSERT INTO main.%1 (run_id, %2) SELECT ?, %2 FROM %3.%1 WHERE run_id = ?")
            .arg(table, columns, schema));
    rows.addBindValue(copy);
    rows.addBindValue(static_cast<qlonglong>(run));
    db.exec(rows, "cannot copy the " + table.toStdString() + " of run " + std::to_string(run));
  }
  return copy;
}

}  // namespace busboy
