"""The things the scene draws, one module each, each owning its VTK actors. No Qt."""
