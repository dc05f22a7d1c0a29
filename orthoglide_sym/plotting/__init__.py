"""The paper's figures: their data (`data`, numpy only) and their drawing (`figures`, matplotlib)."""
