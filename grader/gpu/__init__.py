"""OpenGL: the headless context, the transform-feedback and image renderer, the G-buffer, textures."""
