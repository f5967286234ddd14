"""homebot.nav."""
