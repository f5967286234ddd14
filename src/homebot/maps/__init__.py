"""homebot.maps."""
