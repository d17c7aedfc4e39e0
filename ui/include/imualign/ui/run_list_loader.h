#pragma once
// The history view's query worker: lists a page of runs on its own thread so
// that a filter over a station's 100k runs (a serial substring scans every
// unit: ~0.1 s) never stalls the window. Each request opens the database
// read-only, runs ResultsStore::listRuns and stationIds, and closes it, all on
// the worker thread (QtSql connections belong to the thread that made them).
// Requests are queued calls; answers are signals carrying the request's
// generation, so the view drops an answer that a newer request overtook.

#include "imualign/db/records.h"

#include <QObject>
#include <QStringList>

namespace imualign::ui {

class RunListLoader : public QObject {
    Q_OBJECT
public:
    using QObject::QObject;

    // Runs on the loader's thread (call through a queued invocation).
    void load(quint64 generation, const QString &db_path, const imualign::db::RunFilter &filter, int limit);

signals:
    // error empty: page and stations are the answer; else why the database could not be read.
    void loaded(quint64 generation, const imualign::db::RunPage &page, const QStringList &stations, const QString &error);
};

}  // namespace imualign::ui

Q_DECLARE_METATYPE(imualign::db::RunPage)
