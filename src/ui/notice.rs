//! The notice line: the latest message for the user (a load, a save, an aim, an error),
//! floating at the foot of the 3D view until dismissed or replaced.

/// The message shown, if any.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Notice {
    text: Option<String>,
}

impl Notice {
    /// Shows `text`, replacing what was shown.
    pub fn say(&mut self, text: impl Into<String>) {
        self.text = Some(text.into());
    }

    /// Shows nothing.
    pub fn clear(&mut self) {
        self.text = None;
    }

    /// What is shown.
    pub fn text(&self) -> Option<&str> {
        self.text.as_deref()
    }

    /// Draws the notice at the foot of `view_rect` (the 3D view), above everything else: as a
    /// row of the top bar it pushed every panel down as it came and went, so the next click
    /// could land on the wrong control, and a window could cover it; at the view's top it
    /// would cover the legend.
    pub fn overlay(&mut self, ctx: &egui::Context, view_rect: egui::Rect) {
        let Some(text) = self.text.clone() else {
            return;
        };
        egui::Area::new(egui::Id::unique("notice"))
            .order(egui::Order::Foreground)
            .pivot(egui::Align2::CENTER_BOTTOM)
            .fixed_pos(view_rect.center_bottom() - egui::vec2(0.0, 8.0))
            .show(ctx, |ui| {
                egui::Frame::popup(ui.style()).show(ui, |ui| {
                    ui.horizontal(|ui| {
                        ui.colored_label(egui::Color32::from_rgb(0xE6, 0x9F, 0x00), text);
                        if ui.small_button("dismiss").clicked() {
                            self.clear();
                        }
                    });
                });
            });
    }
}
