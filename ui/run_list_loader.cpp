#include "imualign/ui/run_list_loader.h"

#include "imualign/db/results_store.h"

namespace imualign::ui {

void RunListLoader::load(quint64 generation, const QString &db_path, const db::RunFilter &filter, int limit)
{
    db::RunPage page;
    QStringList stations;
    QString error;
    try {
        const auto store = db::openStationStore(db_path, /*read_only=*/true);
        page = store->listRuns(filter, limit);
        stations = store->stationIds();
    } catch (const std::exception &e) {
        error = QString::fromUtf8(e.what());
    }
    emit loaded(generation, page, stations, error);
}

}  // namespace imualign::ui
