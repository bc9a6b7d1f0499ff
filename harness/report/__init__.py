"""The report: figures, tables, and the markdown/HTML writer."""
