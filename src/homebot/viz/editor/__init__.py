"""The map editor in the browser: a FastAPI server and a canvas page.

FastAPI and uvicorn are only imported when an app is built or served, so
importing this package stays cheap.
"""

from homebot.viz.editor.app import create_app, default_world_path, serve_editor

__all__ = ["create_app", "default_world_path", "serve_editor"]
