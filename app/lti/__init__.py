"""LTI 1.3 Advantage (docs/lti.md): the launch, the people it names, the grades sent back."""
