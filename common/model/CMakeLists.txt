# The networks on Eigen: layers with their backward passes, the VQ-VAE, the generator, the model file.
gazecast_layer(model
  SOURCES
    src/arena.cpp src/layers.cpp src/linear.cpp src/conv1d.cpp src/layer_norm.cpp src/embedding.cpp
    src/attention.cpp src/loss.cpp src/config.cpp src/resblock.cpp src/vq_codec.cpp src/quantizer.cpp
    src/vqvae.cpp src/transformer_block.cpp src/object_encoder.cpp src/token_fusion.cpp src/generator.cpp
    src/features.cpp src/normalizer.cpp src/forecast_model.cpp src/goal_net.cpp src/serving.cpp src/model_file.cpp
  DEPENDS gazecast_core)
