// isr-viewer's settings dialog under Qt Test: a typed widget per setting of the option schema,
// with the schema's range, unit and help, and what it accepts goes through the option parsers.
#include "isrSettingsDialog.h"

#include <QApplication>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QSpinBox>
#include <QTest>

class TestSettingsDialog : public QObject
{
  Q_OBJECT
private slots:
  void everySettingHasATypedWidgetWithTheSchemasRangeUnitAndHelp()
  {
    const vtkISRViewOptions options;
    isrSettingsDialog dialog(options);
    int settings = 0;
    for (const auto& option : vtkISRViewOptions::Table())
    {
      QWidget* field = dialog.GetField(option.Name);
      QCOMPARE(field != nullptr, option.Setting);
      if (!field)
        continue;
      ++settings;
      const auto& schema = *option.Schema;
      QCOMPARE(field->toolTip(), QString::fromStdString(option.Help));
      const QString unit = *schema.Unit ? QString(" ") + schema.Unit : QString();
      switch (schema.Kind)
      {
        case vtkISROptionSchema::Type::Bool:
          QVERIFY2(qobject_cast<QCheckBox*>(field), option.Name.c_str());
          QCOMPARE(qobject_cast<QCheckBox*>(field)->isChecked(), schema.Default != 0);
          break;
        case vtkISROptionSchema::Type::Int:
        {
          auto* box = qobject_cast<QSpinBox*>(field);
          QVERIFY2(box, option.Name.c_str());
          QCOMPARE(box->minimum(), static_cast<int>(schema.Minimum));
          QCOMPARE(box->maximum(), static_cast<int>(schema.Maximum));
          QCOMPARE(box->value(), static_cast<int>(schema.Default));
          QCOMPARE(box->suffix(), unit);
          break;
        }
        case vtkISROptionSchema::Type::Double:
        {
          auto* box = qobject_cast<QDoubleSpinBox*>(field);
          QVERIFY2(box, option.Name.c_str());
          QCOMPARE(box->minimum(), schema.Minimum);
          QCOMPARE(box->maximum(), schema.Maximum);
          QCOMPARE(box->value(), schema.Default);
          QCOMPARE(box->suffix(), unit);
          break;
        }
        default:
          break;
      }
    }
    QVERIFY(settings >= 15);
  }

  void acceptedValuesReachTheOptions()
  {
    isrSettingsDialog dialog{ vtkISRViewOptions() };
    qobject_cast<QCheckBox*>(dialog.GetField("ssao"))->setChecked(true);
    qobject_cast<QSpinBox*>(dialog.GetField("ssao-kernel-size"))->setValue(64);
    qobject_cast<QDoubleSpinBox*>(dialog.GetField("shadow-strength"))->setValue(0.25);
    qobject_cast<QDoubleSpinBox*>(dialog.GetField("cache-budget"))->setValue(512.5);
    dialog.accept();
    QCOMPARE(dialog.result(), static_cast<int>(QDialog::Accepted));
    QVERIFY(dialog.GetOptions().SSAO);
    QCOMPARE(dialog.GetOptions().SSAOKernelSize, 64);
    QCOMPARE(dialog.GetOptions().ShadowStrength, 0.25);
    QCOMPARE(dialog.GetOptions().CacheBudgetMB, 512.5);
  }

  void aDecimalCommaLocaleShowsCommasAndKeepsTheOptionsNumbers()
  {
    // The user's locale formats the spin boxes ("0,45"); the options' text stays the C locale's,
    // so settings persisted under one locale read back under any other.
    const QLocale previous;
    QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
    vtkISRViewOptions options;
    QCOMPARE(QString::fromStdString(options.Set("shadow-strength", "0.45")), QString());
    isrSettingsDialog dialog(options);
    auto* box = qobject_cast<QDoubleSpinBox*>(dialog.GetField("shadow-strength"));
    QVERIFY(box);
    QVERIFY2(box->text().contains("0,45"), qPrintable(box->text()));
    box->setValue(0.3);
    dialog.accept();
    QLocale::setDefault(previous);
    QCOMPARE(dialog.GetOptions().ShadowStrength, 0.3);
    QCOMPARE(QString::fromStdString(dialog.GetOptions().Get("shadow-strength")), QString("0.3"));
  }
};

QTEST_MAIN(TestSettingsDialog)
#include "TestSettingsDialog.moc"
