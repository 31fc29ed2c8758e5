"""The float64 reference: the scene's effects (a registry of terms) evaluated on shading inputs.

The SH formulas themselves live in `grader.sh`; `load_scene` checks a scene's effect
list here, where the registry lives.
"""
