#include "pvgWorkflowPanel.h"

#include <QLabel>
#include <QVBoxLayout>
#include <QWidget>

namespace pvg
{
QWidget* CreateWorkflowPanel(QWidget* parent, const QString& objectName, const QString& help,
  QVBoxLayout*& layout, int minimumWidth)
{
  auto* panel = new QWidget(parent);
  panel->setObjectName(objectName);
  panel->setMinimumWidth(minimumWidth);
  panel->setMaximumWidth(480);
  layout = new QVBoxLayout(panel);
  auto* text = new QLabel(help, panel);
  text->setWordWrap(true);
  layout->addWidget(text);
  return panel;
}
}
