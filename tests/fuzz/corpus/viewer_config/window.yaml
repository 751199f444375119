window_s: 5
history_s: 5
