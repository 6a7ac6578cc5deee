#include "quaternion_widget.h"

#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QVBoxLayout>

#include "cached_disc.h"
#include "sphere_painter.h"

namespace leme::widgets {

namespace {

QDoubleSpinBox* makeField(QWidget* parent, const QString& name, double limit, int decimals,
                          const QString& suffix) {
    auto* field = new QDoubleSpinBox(parent);
    field->setObjectName(name);
    field->setRange(-limit, limit);
    field->setDecimals(decimals);
    field->setSuffix(suffix);
    field->setKeyboardTracking(false);  // act on committed numbers only
    return field;
}

}  // namespace

QuaternionWidget::QuaternionWidget(QWidget* parent)
    : QWidget(parent), fieldPanel_(new QWidget(this)) {
    // paintEvent fills the whole widget first: what lies behind it need not be painted.
    setAttribute(Qt::WA_OpaquePaintEvent);
    const QString degree = QStringLiteral("°");
    eulerFields_ = {makeField(fieldPanel_, QStringLiteral("yaw"), 180.0, 4, degree),
                    makeField(fieldPanel_, QStringLiteral("pitch"), 90.0, 4, degree),
                    makeField(fieldPanel_, QStringLiteral("roll"), 180.0, 4, degree)};
    eulerFields_[0]->setWrapping(true);
    eulerFields_[2]->setWrapping(true);
    componentFields_ = {makeField(fieldPanel_, QStringLiteral("x"), 1.0, 9, {}),
                        makeField(fieldPanel_, QStringLiteral("y"), 1.0, 9, {}),
                        makeField(fieldPanel_, QStringLiteral("z"), 1.0, 9, {}),
                        makeField(fieldPanel_, QStringLiteral("w"), 1.0, 9, {})};

    auto* grid = new QGridLayout(fieldPanel_);
    grid->setContentsMargins(0, 0, 0, 0);
    const QStringList eulerNames{tr("Yaw (Z)"), tr("Pitch (Y)"), tr("Roll (X)")};
    for (int i = 0; i < 3; ++i) {
        grid->addWidget(new QLabel(eulerNames[i], fieldPanel_), i, 0);
        grid->addWidget(eulerFields_[static_cast<std::size_t>(i)], i, 1);
        connect(eulerFields_[static_cast<std::size_t>(i)], &QDoubleSpinBox::valueChanged, this,
                &QuaternionWidget::onEulerEdited);
    }
    const QStringList componentNames{QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("z"),
                                     QStringLiteral("w")};
    for (int i = 0; i < 4; ++i) {
        grid->addWidget(new QLabel(componentNames[i], fieldPanel_), i, 2);
        grid->addWidget(componentFields_[static_cast<std::size_t>(i)], i, 3);
        connect(componentFields_[static_cast<std::size_t>(i)], &QDoubleSpinBox::valueChanged, this,
                &QuaternionWidget::onComponentEdited);
    }

    auto* layout = new QVBoxLayout(this);
    layout->addStretch(1);  // the trackball is painted above the fields
    layout->addWidget(fieldPanel_);
    showValueInFields();
    connect(this, &QuaternionWidget::valueChanged, this,
            [this] { Q_EMIT steeringValueChanged(steeringValue()); });
}

void QuaternionWidget::setSteeringValue(const QList<double>& value) {
    Quat q;
    if (fromSteeringList(value, q)) setValue(q);
}

QList<ValueSignature> QuaternionWidget::acceptedValues() {
    return {{ValueKind::Quaternion, 4, {}},
            {ValueKind::DoubleArray, 4, {dimension::kDimensionless}}};
}

void QuaternionWidget::setValue(const Quat& value) {
    if (dragging_) return;
    value_ = normalized(value);
    showValueInFields();
    update();
}

void QuaternionWidget::applyUserEdit(const Quat& value) {
    const Quat unit = normalized(value);
    if (unit == value_) return;
    value_ = unit;
    showValueInFields();
    update();
    Q_EMIT valueChanged(value_);
}

void QuaternionWidget::onEulerEdited() {
    applyUserEdit(
        fromEuler321({radians(eulerFields_[0]->value()), radians(eulerFields_[1]->value()),
                      radians(eulerFields_[2]->value())}));
    Q_EMIT editingFinished();
}

void QuaternionWidget::onComponentEdited() {
    const Quat typed{componentFields_[0]->value(), componentFields_[1]->value(),
                     componentFields_[2]->value(), componentFields_[3]->value()};
    // Four zeros are no attitude: refused, the fields show the value again.
    if (typed == Quat{0.0, 0.0, 0.0, 0.0}) {
        showValueInFields();
        return;
    }
    applyUserEdit(typed);
    showValueInFields();
    Q_EMIT editingFinished();
}

void QuaternionWidget::showValueInFields() {
    const Euler321 angles = toEuler321(value_);
    const std::array<double, 3> eulerDegrees{degrees(angles.yaw), degrees(angles.pitch),
                                             degrees(angles.roll)};
    for (std::size_t i = 0; i < 3; ++i) {
        const QSignalBlocker block(eulerFields_[i]);
        eulerFields_[i]->setValue(eulerDegrees[i]);
    }
    for (std::size_t i = 0; i < 4; ++i) {
        const QSignalBlocker block(componentFields_[i]);
        componentFields_[i]->setValue(value_[i]);
    }
}

QRectF QuaternionWidget::trackballArea() const {
    const int bottom = fieldPanel_->isVisible() ? fieldPanel_->geometry().top() : height();
    return QRectF(0, 0, width(), bottom).adjusted(20, 20, -20, -8);
}

void QuaternionWidget::paintEvent(QPaintEvent* /*event*/) {
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.fillRect(rect(), palette().window());
    const QRectF area = trackballArea();
    const QPointF centre = OrthographicView::discCentre(area);
    const double radius = OrthographicView::discRadius(area);

    // The trackball: a translucent ball, so the gizmo inside stays readable.
    drawCachedDisc(painter, centre, radius, QStringLiteral("trackball"),
                   [](QPainter& into, const QPointF& c, double r) {
                       QRadialGradient ball(c + QPointF(-0.3 * r, -0.35 * r), 1.3 * r);
                       ball.setColorAt(0.0, QColor(255, 255, 255, 230));
                       ball.setColorAt(1.0, QColor(150, 165, 190, 200));
                       into.setPen(QPen(QColor(80, 90, 110), 1.0));
                       into.setBrush(ball);
                       into.drawEllipse(c, r, r);
                   });

    SpherePainter sphere(painter, view_, area);
    sphere.drawGreatCircle({0, 0, 1}, QColor(120, 130, 150));
    // Reference axes, faint and short, so the body axes read as a rotation of them.
    const std::array<QColor, 3> colours{QColor(210, 40, 40), QColor(30, 160, 40),
                                        QColor(40, 80, 220)};
    const std::array<Vec3, 3> axes{Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}};
    for (std::size_t i = 0; i < 3; ++i) {
        QColor faint = colours[i];
        faint.setAlphaF(0.3f);
        sphere.drawArrow(0.5 * axes[i], faint, 1.0);
    }
    // Body axes, the farthest first so the nearest is drawn on top.
    std::array<std::size_t, 3> order{0, 1, 2};
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return view_.depth(rotate(value_, axes[a])) < view_.depth(rotate(value_, axes[b]));
    });
    const QStringList names{QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("z")};
    for (std::size_t i : order)
        sphere.drawArrow(0.85 * rotate(value_, axes[i]), colours[i], 4.0,
                         names[static_cast<int>(i)]);
}

void QuaternionWidget::mousePressEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton) return;
    dragging_ = true;
    pressPoint_ = view_.pointOnSphere(event->position(), trackballArea());
    pressValue_ = value_;
}

void QuaternionWidget::mouseMoveEvent(QMouseEvent* event) {
    if (!dragging_) return;
    const Vec3 current = view_.pointOnSphere(event->position(), trackballArea());
    const Vec3 axis = cross(pressPoint_, current);
    const double angle = std::atan2(norm(axis), dot(pressPoint_, current));
    if (norm(axis) < 1e-12) return;
    // The drag turns the body in the reference frame: the increment multiplies from the left.
    applyUserEdit(multiply(fromAxisAngle(axis, angle), pressValue_));
}

void QuaternionWidget::mouseReleaseEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || !dragging_) return;
    dragging_ = false;
    Q_EMIT editingFinished();
}

}  // namespace leme::widgets
