"""What a clause does among the others: roles, asides, restating, corrections, placing."""
