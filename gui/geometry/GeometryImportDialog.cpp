#include "gui/geometry/GeometryImportDialog.h"

#include <stdexcept>

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace keelson::gui {

namespace {

constexpr LengthUnit units[] = {LengthUnit::Millimetre, LengthUnit::Centimetre, LengthUnit::Metre,
                                LengthUnit::Inch, LengthUnit::Foot};
constexpr Axis axes[] = {Axis::PlusX, Axis::MinusX, Axis::PlusY, Axis::MinusY, Axis::PlusZ, Axis::MinusZ};

QComboBox* axisBox(QWidget* parent, Axis chosen)
{
    auto* box = new QComboBox(parent);
    for (const Axis a : axes) {
        box->addItem(QString::fromUtf8(toString(a)), static_cast<int>(a));
        if (a == chosen) box->setCurrentIndex(box->count() - 1);
    }
    return box;
}

QString range(double a, double b)
{
    return QStringLiteral("%1 \u2026 %2 m").arg(a, 0, 'g', 5).arg(b, 0, 'g', 5);
}

}  // namespace

BoundingBox convertedBoundingBox(const BoundingBox& box, LengthUnit unit, Axis forward, Axis up)
{
    const Tensor3 A = AxisConvention{forward, up}.toKeelson();
    const double f = metresPer(unit);
    BoundingBox out;
    // A is a signed permutation, so the box's corners map onto the converted box's corners.
    for (int corner = 0; corner < 8; ++corner) {
        const Vec3 p((corner & 1) ? box.max.x() : box.min.x(), (corner & 2) ? box.max.y() : box.min.y(),
                     (corner & 4) ? box.max.z() : box.min.z());
        const Vec3 q = f * (A * p);
        out.min = corner == 0 ? q : Vec3(out.min.cwiseMin(q));
        out.max = corner == 0 ? q : Vec3(out.max.cwiseMax(q));
    }
    return out;
}

GeometryImportDialog::GeometryImportDialog(const QString& file, const BoundingBox& fileBox, int triangles,
                                           const nlohmann::json& caseDocument, QWidget* parent)
    : QDialog(parent), file_(file), fileBox_(fileBox), caseDocument_(caseDocument)
{
    setWindowTitle(tr("Import geometry"));
    setObjectName(QStringLiteral("geometryImportDialog"));
    auto* layout = new QVBoxLayout(this);
    auto* about = new QLabel(tr("<b>%1</b><br>%2 triangles, in %3")
                                 .arg(QFileInfo(file).fileName().toHtmlEscaped())
                                 .arg(triangles)
                                 .arg(QFileInfo(file).absolutePath().toHtmlEscaped()),
                             this);
    about->setWordWrap(true);
    layout->addWidget(about);

    auto* form = new QFormLayout();
    name_ = new QLineEdit(QString::fromStdString(defaultSurfaceName(file, caseDocument)), this);
    name_->setToolTip(tr("The surface's name in the case: hull, propeller, rudder, ..."));
    form->addRow(tr("&Name:"), name_);
    unit_ = new QComboBox(this);
    for (const LengthUnit u : units) {
        unit_->addItem(QString::fromUtf8(toString(u)), static_cast<int>(u));
        if (u == LengthUnit::Metre) unit_->setCurrentIndex(unit_->count() - 1);
    }
    unit_->setToolTip(tr("The length unit of the file's coordinates"));
    form->addRow(tr("Length &unit:"), unit_);
    up_ = axisBox(this, Axis::PlusZ);
    up_->setToolTip(tr("The file's axis that points up; it becomes +z"));
    form->addRow(tr("&Up axis:"), up_);
    forward_ = axisBox(this, Axis::PlusX);
    forward_->setToolTip(tr("The file's axis that points to the bow; it becomes +x"));
    form->addRow(tr("&Forward axis:"), forward_);
    layout->addLayout(form);

    box_ = new QLabel(this);
    box_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(box_);
    problem_ = new QLabel(this);
    problem_->setWordWrap(true);
    problem_->setStyleSheet(QStringLiteral("color: #b00;"));
    layout->addWidget(problem_);

    buttons_ = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons_->button(QDialogButtonBox::Ok)->setText(tr("&Import"));
    connect(buttons_, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons_);

    connect(name_, &QLineEdit::textChanged, this, &GeometryImportDialog::update);
    for (QComboBox* box : {unit_, up_, forward_}) {
        connect(box, qOverload<int>(&QComboBox::currentIndexChanged), this, &GeometryImportDialog::update);
    }
    update();
}

SurfaceImportChoice GeometryImportDialog::choice() const
{
    SurfaceImportChoice c;
    c.file = QFileInfo(file_).absoluteFilePath();
    c.name = name_->text().trimmed().toStdString();
    c.unit = static_cast<LengthUnit>(unit_->currentData().toInt());
    c.upAxis = static_cast<Axis>(up_->currentData().toInt());
    c.forwardAxis = static_cast<Axis>(forward_->currentData().toInt());
    return c;
}

void GeometryImportDialog::update()
{
    const SurfaceImportChoice c = choice();
    QString problem = surfaceNameProblem(c.name, caseDocument_);
    try {
        const BoundingBox b = convertedBoundingBox(fileBox_, c.unit, c.forwardAxis, c.upAxis);
        const Vec3 span = b.span();
        box_->setText(tr("In Keelson's axes (x to the bow, y to port, z up):<br>"
                         "x %1 (length %4 m)<br>y %2 (beam %5 m)<br>z %3 (height %6 m)")
                          .arg(range(b.min.x(), b.max.x()), range(b.min.y(), b.max.y()),
                               range(b.min.z(), b.max.z()))
                          .arg(span.x(), 0, 'g', 5)
                          .arg(span.y(), 0, 'g', 5)
                          .arg(span.z(), 0, 'g', 5));
    } catch (const std::invalid_argument&) {
        box_->setText(QString());
        if (problem.isEmpty()) problem = tr("the up and forward axes must not be parallel");
    }
    problem_->setText(problem);
    buttons_->button(QDialogButtonBox::Ok)->setEnabled(problem.isEmpty());
}

QString GeometryImportDialog::boxText() const { return box_->text(); }
QString GeometryImportDialog::problem() const { return problem_->text(); }

void GeometryImportDialog::setName(const QString& name) { name_->setText(name); }

void GeometryImportDialog::setUnit(LengthUnit unit)
{
    unit_->setCurrentIndex(unit_->findData(static_cast<int>(unit)));
}

void GeometryImportDialog::setAxes(Axis forward, Axis up)
{
    forward_->setCurrentIndex(forward_->findData(static_cast<int>(forward)));
    up_->setCurrentIndex(up_->findData(static_cast<int>(up)));
}

}  // namespace keelson::gui
