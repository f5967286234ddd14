"""homebot.sim."""
