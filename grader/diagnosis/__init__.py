"""Say what is wrong with a shader: the evidence gathered and the known mistakes' models and messages."""
