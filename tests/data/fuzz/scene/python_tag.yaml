!!python/object/apply:os.system ['touch /tmp/semmem_pwned']
