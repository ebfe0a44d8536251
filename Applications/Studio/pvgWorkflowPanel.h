/**
 * @file pvgWorkflowPanel.h
 * @brief The frame every workflow's dock panel starts from.
 */
#ifndef pvgWorkflowPanel_h
#define pvgWorkflowPanel_h

#include <QString>

class QVBoxLayout;
class QWidget;

namespace pvg
{
/**
 * A panel of a steady width (its figures change with every stroke; the view beside it should
 * not) with a word-wrapped help text (rich text) at the top. `layout` receives the panel's
 * vertical layout, to which the workflow adds its groups.
 */
QWidget* CreateWorkflowPanel(QWidget* parent, const QString& objectName, const QString& help,
  QVBoxLayout*& layout, int minimumWidth = 280);
}

#endif
