// The scripted user's steering: random compatible values typed into the model tree's value
// cells or given to its context menu, the console's journal commands, Edit > Undo and Redo.

#include <QUndoStack>
#include <algorithm>
#include <cmath>

#include "bench/soak/soak.h"
#include "kernel/literal.h"
#include "views/console_panel.h"
#include "views/model_tree_model.h"

using namespace leme::gui;

namespace leme::soak {

QString Soak::randomValue(const Field& field, const QString& current, std::optional<int> element) {
    const FieldMeta& meta = field.meta();
    const bool bounded = std::isfinite(meta.min) && std::isfinite(meta.max);
    auto number = [&](double now) {
        if (!std::isfinite(now)) now = 0.0;
        double v = 0.0;
        if (bounded && chance(0.7)) {
            // Across the range (log-uniform when it spans decades above zero).
            if (meta.min > 0 && meta.max / meta.min > 1e3) {
                v = std::exp(uniform(std::log(meta.min), std::log(meta.max)));
            } else {
                v = uniform(meta.min, meta.max);
            }
        } else {
            // Near the present value, as a user nudges it.
            const double scale = std::abs(now) > 1e-9 ? std::abs(now) : 1.0;
            v = now + std::normal_distribution<double>(0.0, 0.1)(rng_) * scale;
        }
        if (chance(0.03)) v = meta.min > -1e300 ? meta.min : (meta.max < 1e300 ? meta.max : v);
        return std::clamp(v, meta.min, meta.max);
    };
    std::vector<double> now;
    if (auto literal = parseLiteral(current.toStdString())) {
        for (const std::string& item : literal->items) {
            bool ok = false;
            const double d = QString::fromStdString(item).toDouble(&ok);
            now.push_back(ok ? d : 0.0);
        }
    }
    auto nowAt = [&](std::size_t i) { return i < now.size() ? now[i] : 0.0; };
    switch (field.type()) {
        case FieldType::Bool:
            return chance(0.5) ? QStringLiteral("true") : QStringLiteral("false");
        case FieldType::Int32:
        case FieldType::Int64: {
            const double lo = std::isfinite(meta.min) ? meta.min : nowAt(0) - 5;
            const double hi = std::isfinite(meta.max) ? meta.max : nowAt(0) + 5;
            double v = (hi - lo) < 1e6 ? std::round(uniform(lo, hi))
                                       : std::round(nowAt(0) + uniform(-5, 5));
            v = std::clamp(v, std::max(lo, -2e9), std::min(hi, 2e9));
            return QString::number(qint64(v));
        }
        case FieldType::Enum: {
            if (meta.enumNames.empty()) return QStringLiteral("0");
            return QString::fromStdString(any(meta.enumNames));
        }
        case FieldType::Double:
            return QString::fromStdString(formatDouble(number(nowAt(0))));
        case FieldType::Quaternion: {
            std::normal_distribution<double> n(0.0, 1.0);
            double q[4] = {n(rng_), n(rng_), n(rng_), n(rng_)};
            const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
            QStringList items;
            for (double c : q) items << QString::fromStdString(formatDouble(c / norm));
            return QLatin1Char('[') + items.join(QLatin1Char(',')) + QLatin1Char(']');
        }
        case FieldType::Vector3:
        case FieldType::DoubleArray: {
            if (element)
                return QString::fromStdString(formatDouble(number(nowAt(std::size_t(*element)))));
            QStringList items;
            for (std::size_t i = 0; i < field.count(); ++i)
                items << QString::fromStdString(formatDouble(number(nowAt(i))));
            return QLatin1Char('[') + items.join(QLatin1Char(',')) + QLatin1Char(']');
        }
        case FieldType::String:
            break;
    }
    return {};
}

bool Soak::randomCommand(QString& action, QString& target, QString& value) {
    if (steerable_.empty()) return false;
    views::ModelTreeModel* tree = window_.treeModel();
    // Unforce what the script forced, now and then, and always when much is forced.
    if (!forced_.empty() && (forced_.size() > kMaxForced || chance(0.2))) {
        auto it = forced_.begin();
        std::advance(it, pick(int(forced_.size())));
        action = QStringLiteral("unforce");
        target = *it;
        forced_.erase(it);
        return true;
    }
    const Field& field = *any(steerable_);
    target = QString::fromStdString(field.path());
    std::optional<int> element;
    const bool elementwise =
        field.type() == FieldType::Vector3 || field.type() == FieldType::DoubleArray;
    if (elementwise && chance(0.4)) {
        element = pick(int(field.count()));
        target += QStringLiteral("[%1]").arg(*element);
    }
    const QModelIndex row = tree->indexOfPath(QString::fromStdString(field.path()));
    const QString current = row.isValid() ? tree->valueTextOf(row) : QString();
    value = randomValue(field, current, element);
    // Inputs and parameters are set or forced; an output only forced (a set is overwritten at
    // its next computation, and thesis Fig 5.9's forcing of an output is what is interesting).
    const bool force = field.meta().kind == FieldKind::Output ? chance(0.6) : chance(0.25);
    action = force ? QStringLiteral("force") : QStringLiteral("set");
    if (force) forced_.insert(target);
    return true;
}

// The model tree: the edit of a value cell (setData) or the context menu's Set/Force/Unforce,
// all of which end in ModelTreeModel::steer and the one steering path.
void Soak::steerTree() {
    QString action, target, value;
    if (!randomCommand(action, target, value)) return count("steer", "none");
    views::ModelTreeModel* tree = window_.treeModel();
    QModelIndex row = tree->indexOfPath(target);
    if (!row.isValid()) return count("steer", "no-row");
    if (action == QLatin1String("set") && chance(0.5)) {
        // Typed into the value cell.
        tree->setData(row.siblingAtColumn(views::ModelTreeModel::ValueColumn), value, Qt::EditRole);
    } else {
        const SteeringAction a = action == QLatin1String("set")     ? SteeringAction::Set
                                 : action == QLatin1String("force") ? SteeringAction::Force
                                                                    : SteeringAction::Unforce;
        tree->steer(row, a, value);
    }
    count("steer", action.toLatin1().constData());
}

// The console: a journal command typed and entered.
void Soak::steerConsole() {
    QString action, target, value;
    if (!randomCommand(action, target, value)) return count("console", "none");
    window_.console()->execute(action + QLatin1Char(' ') + target +
                               (value.isEmpty() ? QString() : QLatin1Char(' ') + value));
    count("console", action.toLatin1().constData());
}

// Edit > Undo / Redo.
void Soak::undoRedo() {
    QUndoStack* undo = window_.undoStack();
    if (chance(0.7) && undo->canUndo()) {
        undo->undo();
        count("undo", "undo");
    } else if (undo->canRedo()) {
        undo->redo();
        count("undo", "redo");
    } else {
        count("undo", "nothing");
    }
}

}  // namespace leme::soak
