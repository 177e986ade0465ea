# coupling/: populated by later issues
