#include <QTest>
class TstCentralReplication : public QObject { Q_OBJECT };
QTEST_GUILESS_MAIN(TstCentralReplication)
#include "tst_central_replication.moc"
