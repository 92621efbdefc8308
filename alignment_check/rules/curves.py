"""Vertical-curve rules (VC-R, VC-L): see the JTG issue; registered when implemented."""
