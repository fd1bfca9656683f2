# examples: added as they exist
