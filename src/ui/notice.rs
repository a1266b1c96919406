//! The notice line: the latest message for the user (a load, a save, an aim, an undo, an
//! error), floating at the foot of the 3D view. A new message replaces the one shown; each
//! goes by itself after a few seconds ([`INFO_S`], errors [`ERROR_S`]), or at "dismiss". An
//! Undo says what it undid, which replaces the notice of what was undone (an aim's, say).

/// How long an ordinary message stays (s).
pub const INFO_S: f64 = 5.0;

/// How long an error stays (s): long enough to read a path and a line number.
pub const ERROR_S: f64 = 12.0;

/// What kind of message is shown: how long it stays and its colour.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum NoticeKind {
    /// Something done (saved, loaded, aimed, undid).
    #[default]
    Info,
    /// Something that failed or was refused.
    Error,
}

impl NoticeKind {
    /// How long a message of this kind stays (s).
    pub fn lasts_s(self) -> f64 {
        match self {
            Self::Info => INFO_S,
            Self::Error => ERROR_S,
        }
    }
}

/// The message shown, if any.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Notice {
    text: Option<String>,
    kind: NoticeKind,
    /// When it was first drawn (egui's clock, s); it goes [`NoticeKind::lasts_s`] after.
    shown_at_s: Option<f64>,
}

impl Notice {
    /// Shows `text`, replacing what was shown.
    pub fn say(&mut self, text: impl Into<String>) {
        self.show(text.into(), NoticeKind::Info);
    }

    /// Shows the error `text`, replacing what was shown; it stays longer.
    pub fn warn(&mut self, text: impl Into<String>) {
        self.show(text.into(), NoticeKind::Error);
    }

    /// Shows what was done, or why it failed.
    pub fn report(&mut self, outcome: Result<String, String>) {
        match outcome {
            Ok(text) => self.say(text),
            Err(text) => self.warn(text),
        }
    }

    fn show(&mut self, text: String, kind: NoticeKind) {
        *self = Self {
            text: Some(text),
            kind,
            shown_at_s: None,
        };
    }

    /// Shows nothing.
    pub fn clear(&mut self) {
        *self = Self::default();
    }

    /// What is shown.
    pub fn text(&self) -> Option<&str> {
        self.text.as_deref()
    }

    /// The kind of what is shown.
    pub fn kind(&self) -> NoticeKind {
        self.kind
    }

    /// Draws the notice at the foot of `view_rect` (the 3D view), above everything else: as a
    /// row of the top bar it pushed every panel down as it came and went, so the next click
    /// could land on the wrong control, and a window could cover it; at the view's top it
    /// would cover the legend. Clears it once its time is up.
    pub fn overlay(&mut self, ctx: &egui::Context, view_rect: egui::Rect) {
        let Some(text) = self.text.clone() else {
            return;
        };
        let now_s = ctx.input(|i| i.time);
        let since_s = *self.shown_at_s.get_or_insert(now_s);
        let left_s = self.kind.lasts_s() - (now_s - since_s);
        if left_s <= 0.0 {
            self.clear();
            return;
        }
        ctx.request_repaint_after(std::time::Duration::from_secs_f64(left_s));
        let colour = match self.kind {
            NoticeKind::Info => egui::Color32::from_rgb(0xE6, 0x9F, 0x00),
            NoticeKind::Error => egui::Color32::from_rgb(0xD5, 0x5E, 0x00),
        };
        egui::Area::new(egui::Id::unique("notice"))
            .order(egui::Order::Foreground)
            .pivot(egui::Align2::CENTER_BOTTOM)
            .fixed_pos(view_rect.center_bottom() - egui::vec2(0.0, 8.0))
            .constrain_to(view_rect)
            .show(ctx, |ui| {
                ui.set_max_width(view_rect.width() - 16.0);
                egui::Frame::popup(ui.style()).show(ui, |ui| {
                    ui.horizontal_wrapped(|ui| {
                        ui.colored_label(colour, text);
                        if ui.small_button("dismiss").clicked() {
                            self.clear();
                        }
                    });
                });
            });
    }
}
