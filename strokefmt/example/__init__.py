"""Example-based painting (Guo Yan-wen et al., "Example based painting generation", 2006)."""
