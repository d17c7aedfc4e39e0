#include "imualign/ui/result_tile.h"

#include <QLabel>
#include <QVBoxLayout>

namespace imualign::ui {

ResultTile::ResultTile(int slot, const QString &serial, const UnitAnalysis *a, const QString &why_not, QWidget *parent) : QFrame(parent)
{
    setObjectName(!a ? QStringLiteral("tileNone") : a->pass ? QStringLiteral("tilePass") : QStringLiteral("tileFail"));
    setProperty("slot", slot);
    setProperty("verdict", !a ? QStringLiteral("none") : a->pass ? QStringLiteral("pass") : QStringLiteral("fail"));
    auto *l = new QVBoxLayout(this);
    l->setContentsMargins(16, 10, 16, 12);
    l->setSpacing(2);
    auto *title = new QLabel(tr("Slot %1  ·  %2").arg(slot + 1).arg(serial), this);
    title->setObjectName(QStringLiteral("tileSerial"));
    auto *verdict = new QLabel(!a ? tr("NO RESULT") : a->pass ? tr("PASS") : tr("FAIL"), this);
    verdict->setObjectName(QStringLiteral("tileVerdict"));
    if (!a)
        verdict->setStyleSheet(QStringLiteral("font-size: 30pt;"));
    QString reason = why_not;
    if (a && a->pass)
        reason = tr("All limits met");
    else if (a && !a->reasons.empty())
        reason = QString::fromStdString(a->reasons.front()) +
                 (a->reasons.size() > 1 ? tr(" (+%1 more)").arg(a->reasons.size() - 1) : QString());
    auto *why = new QLabel(reason, this);
    why->setObjectName(QStringLiteral("tileReason"));
    why->setWordWrap(true);
    why->setToolTip(a ? QString::fromStdString(a->reasonText()) : reason);
    l->addWidget(title);
    l->addWidget(verdict);
    l->addWidget(why);
    if (a && a->has_matrix) {
        static const char *ax = "xyz";
        QString angles = tr("Misalignment (deg)") + QLatin1Char('\n');
        int n = 0;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) {
                if (i == j)
                    continue;
                angles += QStringLiteral("φ%1%2 %3").arg(QLatin1Char(ax[i])).arg(QLatin1Char(ax[j])).arg(a->decomposition.phi_deg(i, j), 8, 'f', 4);
                angles += (++n % 2 == 0) ? QStringLiteral("\n") : QStringLiteral("   ");
            }
        auto *al = new QLabel(angles.trimmed(), this);
        al->setObjectName(QStringLiteral("tileAngles"));
        l->addWidget(al);
    }
    l->addStretch(1);
}

}  // namespace imualign::ui
