"""``python -m nets.seeds``: regenerate the shipped seed YAML files."""

from nets.seeds import write_shipped_files

for path in write_shipped_files():
    print(f"wrote {path}")
