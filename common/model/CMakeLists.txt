# The networks on Eigen: layers with their backward passes, the VQ-VAE, the generator, the model file.
gazecast_layer(model
  SOURCES
    src/arena.cpp src/layers.cpp src/linear.cpp src/conv1d.cpp src/layer_norm.cpp src/embedding.cpp
    src/attention.cpp src/loss.cpp src/config.cpp src/resblock.cpp src/vq_codec.cpp src/quantizer.cpp
    src/vqvae.cpp src/transformer_block.cpp src/object_encoder.cpp src/token_fusion.cpp src/generator.cpp
    src/kernels.cpp src/kernels_avx2.cpp src/kernels_avx512.cpp
    src/features.cpp src/normalizer.cpp src/forecast_model.cpp src/goal_net.cpp src/serving.cpp src/model_file.cpp
  DEPENDS gazecast_core)
# The Affine variants (kernels.hpp): each compiled for its instruction set, picked at run time.
set_source_files_properties(src/kernels_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
# GCC 12's avx512fintrin.h trips -W(maybe-)uninitialized on its own _mm512_undefined values inside Eigen's
# packet code: false positives there.
set_source_files_properties(src/kernels_avx512.cpp PROPERTIES COMPILE_OPTIONS
                            "-mavx512f;-mavx2;-mfma;$<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>;-Wno-uninitialized")
