# output/: populated by later issues
