# geometry/: populated by later issues
