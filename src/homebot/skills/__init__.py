"""homebot.skills."""
