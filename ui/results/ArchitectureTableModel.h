#pragma once

#include <QAbstractTableModel>
#include <QSortFilterProxyModel>
#include <vector>

#include "core/study/StudyMetrics.h"

namespace tmsarch::ui {

class MetricBrushes;
class StudyResults;

// Every architecture of the study with its complexity and metrics, one row
// per StudyResults row; a tuned study's candidates also have their tuned
// objective and its gain over the nominal (docs/method.md#tuning). Qt::UserRole gives the number a column sorts by
// (unknown values sort last).
class ArchitectureTableModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  enum Column {
    Id,
    Status,
    Pareto,
    Valves,
    TJunctions,
    Crosses,
    Factor,
    MultiwayFactor,
    Lines,
    Objective,
    TunedObjective,
    Gain,
    Energy,
    HeatTime,
    BatteryRise,
    Sequence,
    ColumnCount
  };
  static constexpr int SortRole = Qt::UserRole;

  explicit ArchitectureTableModel(StudyResults* results, QObject* parent = nullptr);
  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

 private:
  StudyResults* results_;
};

// Sorting by number and filtering by id text, "verified only", "Pareto
// only" and the brushed ranges of the parallel-coordinates view.
class ArchitectureFilterProxy : public QSortFilterProxyModel {
  Q_OBJECT
 public:
  explicit ArchitectureFilterProxy(StudyResults* results, QObject* parent = nullptr);
  void setIdFilter(const QString& text);
  void setVerifiedOnly(bool on);
  void setParetoOnly(bool on);
  void setBrushes(const MetricBrushes* brushes);  // filters again whenever they change

 protected:
  bool filterAcceptsRow(int sourceRow, const QModelIndex& sourceParent) const override;
  bool lessThan(const QModelIndex& left, const QModelIndex& right) const override;

 private:
  StudyResults* results_;
  QString id_;
  bool verifiedOnly_ = false;
  bool paretoOnly_ = false;
  const MetricBrushes* brushes_ = nullptr;
};

}  // namespace tmsarch::ui
