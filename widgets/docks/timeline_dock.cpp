#include "widgets/docks/timeline_dock.h"

#include "widgets/document/timeline.h"

#include <QAction>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <QSpinBox>
#include <QStyle>
#include <QToolButton>

namespace mien::widgets {

TimelineDock::TimelineDock(Timeline* timeline, QWidget* parent) : QDockWidget(tr("Timeline"), parent), m_timeline(timeline) {
  setObjectName(QStringLiteral("TimelineDock"));
  auto* body = new QWidget(this);
  auto* row = new QHBoxLayout(body);
  row->setContentsMargins(6, 2, 6, 2);
  auto button = [&](QStyle::StandardPixmap icon, const QString& tip, const QKeySequence& key) {
    auto* action = new QAction(style()->standardIcon(icon), tip, this);
    action->setShortcut(key);
    action->setShortcutContext(Qt::WindowShortcut);
    action->setToolTip(QStringLiteral("%1 (%2)").arg(tip, key.toString(QKeySequence::NativeText)));
    addAction(action);  // the shortcut works wherever the window has focus
    auto* b = new QToolButton(body);
    b->setDefaultAction(action);
    b->setAutoRaise(true);
    row->addWidget(b);
    return b;
  };
  m_start = button(QStyle::SP_MediaSkipBackward, tr("To the start"), QKeySequence(Qt::Key_Home));
  m_back = button(QStyle::SP_MediaSeekBackward, tr("A frame back"), QKeySequence(Qt::Key_Comma));
  m_play = button(QStyle::SP_MediaPlay, tr("Play or pause"), QKeySequence(Qt::Key_Space));
  m_play->defaultAction()->setCheckable(true);
  m_forward = button(QStyle::SP_MediaSeekForward, tr("A frame on"), QKeySequence(Qt::Key_Period));
  m_scrub = new QSlider(Qt::Horizontal, body);
  m_scrub->setToolTip(tr("Scrub through the clip"));
  row->addWidget(m_scrub, 1);
  m_clock = new QLabel(body);
  m_clock->setMinimumWidth(60);
  row->addWidget(m_clock);
  m_frame = new QSpinBox(body);
  m_frame->setToolTip(tr("The frame shown"));
  m_frame->setKeyboardTracking(false);
  row->addWidget(m_frame);
  row->addWidget(new QLabel(tr("of"), body));
  m_frames = new QSpinBox(body);
  m_frames->setRange(1, 100000);
  m_frames->setToolTip(tr("The clip's length in frames"));
  m_frames->setKeyboardTracking(false);
  row->addWidget(m_frames);
  m_fps = new QDoubleSpinBox(body);
  m_fps->setRange(1, 240);
  m_fps->setDecimals(2);
  m_fps->setSuffix(tr(" fps"));
  m_fps->setToolTip(tr("Frames per second"));
  m_fps->setKeyboardTracking(false);
  row->addWidget(m_fps);
  m_loop = new QCheckBox(tr("Loop"), body);
  m_loop->setToolTip(tr("Start over at the end of the clip"));
  row->addWidget(m_loop);
  m_owner = new QLabel(body);
  m_owner->setMinimumWidth(120);
  row->addWidget(m_owner);
  setWidget(body);

  connect(m_start->defaultAction(), &QAction::triggered, m_timeline, [this] { m_timeline->setTime(0.0); });
  connect(m_back->defaultAction(), &QAction::triggered, m_timeline, [this] { m_timeline->step(-1); });
  connect(m_forward->defaultAction(), &QAction::triggered, m_timeline, [this] { m_timeline->step(1); });
  connect(m_play->defaultAction(), &QAction::triggered, m_timeline, [this](bool on) { m_timeline->setPlaying(on); });
  connect(m_scrub, &QSlider::valueChanged, m_timeline, [this](int f) {
    if (f != m_timeline->frame()) m_timeline->setFrame(f);
  });
  connect(m_frame, &QSpinBox::valueChanged, m_timeline, [this](int f) {
    if (f != m_timeline->frame()) m_timeline->setFrame(f);
  });
  connect(m_frames, &QSpinBox::valueChanged, m_timeline, &Timeline::setFrames);
  connect(m_fps, &QDoubleSpinBox::valueChanged, m_timeline, &Timeline::setFps);
  connect(m_loop, &QCheckBox::toggled, m_timeline, &Timeline::setLoop);
  connect(m_timeline, &Timeline::timeChanged, this, &TimelineDock::showTime);
  connect(m_timeline, &Timeline::rangeChanged, this, &TimelineDock::showRange);
  connect(m_timeline, &Timeline::loopChanged, m_loop, &QCheckBox::setChecked);
  connect(m_timeline, &Timeline::playingChanged, this, [this](bool on) {
    m_play->defaultAction()->setChecked(on);
    m_play->defaultAction()->setIcon(style()->standardIcon(on ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
  });
  m_loop->setChecked(m_timeline->loop());
  showRange();
}

void TimelineDock::showRange() {
  const QSignalBlocker a(m_scrub), b(m_frame), c(m_frames), d(m_fps);
  m_scrub->setRange(0, m_timeline->frames());
  m_frame->setRange(0, m_timeline->frames());
  m_frames->setValue(m_timeline->frames());
  m_fps->setValue(m_timeline->fps());
  m_owner->setText(m_timeline->owner() ? m_timeline->label() : tr("Nothing to play"));
  showTime();
}

void TimelineDock::showTime() {
  const QSignalBlocker a(m_scrub), b(m_frame);
  m_scrub->setValue(m_timeline->frame());
  m_frame->setValue(m_timeline->frame());
  m_clock->setText(tr("%1 s").arg(m_timeline->time(), 0, 'f', 2));
}

}  // namespace mien::widgets
