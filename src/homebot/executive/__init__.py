"""homebot.executive."""
