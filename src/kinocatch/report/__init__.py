"""Reports and figures: REPORT.md, the tables as text, and every figure the stages draw."""
