# borg_generate() for a target made in the parent directory.
borg_generate(TARGET install_intree_consumer CONFIG ../consumer/behaviors.config
              NAMESPACE consumer_behaviors DOT graphs/consumer.dot)
