%YAML:1.0
---
autoland_model: hinzmann-texture-forest
version: 1
feature_count: 22
forest:
   format: 3
   is_classifier: 1
   var_all: 23
   var_count: 22
   ord_var_count: 22
   cat_var_count: 1
   training_params:
      use_surrogates: 0
      max_categories: 10
      regression_accuracy: 0.
      max_depth: 12
      min_sample_count: 2
      cross_validation_folds: 0
      nactive_vars: 0
   global_var_idx: 1
   var_idx: [ 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16,
       17, 18, 19, 20, 21 ]
   var_type: [ 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 1 ]
   cat_ofs: [ 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
       0, 0 ]
   class_labels: [ 0, 1 ]
   missing_subst: [ 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0., 0.,
       0., 0., 0., 0., 0., 0., 0., 0., 0., 0. ]
   oob_error: 0.
   ntrees: 50
   trees:
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:16, quality:1.2540000152587891e+02,
                      le:7.4444448947906494e-01 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:8.8163269042968750e+01,
                      le:6.2052696943283081e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:7.0084213256835938e+01,
                      le:1.5307381749153137e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:6.8224998474121094e+01,
                      le:9.8941528797149658e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:80., le:5.3984917700290680e-02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:1.2961674499511719e+02,
                      le:2.8888888657093048e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:101., le:5.4836697876453400e-02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:6.9454544067382812e+01,
                      le:4.4444445520639420e-03 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:22., le:5.9589457511901855e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:16, quality:1.2735042572021484e+02,
                      le:7.8388887643814087e-01 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:117., le:6.2000608444213867e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:1.3268571472167969e+02,
                      le:3.6666668951511383e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:105., le:6.0312116146087646e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:18, quality:1.2760713958740234e+02,
                      le:1.2395079247653484e-03 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:6.0691356658935547e+01,
                      le:5.5555556900799274e-04 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:4.6625000000000000e+01,
                      le:9.2692077159881592e-03 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:21, quality:8.2025970458984375e+01,
                      le:9.3351846933364868e-01 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:7.5666664123535156e+01,
                      le:2.8333334252238274e-02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:10, quality:3., le:6.1111114919185638e-03 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:18, quality:1.3247706604003906e+02,
                      le:1.6303900629281998e-03 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:6.5548652648925781e+01,
                      le:9.3474763631820679e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:10, quality:2.4666666030883789e+01,
                      le:5.5555556900799274e-04 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:21, quality:3., le:9.1512078046798706e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:4.6291137695312500e+01,
                      le:2.7243498712778091e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:4.3426666259765625e+01,
                      le:5.5555556900799274e-04 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:5.5965518951416016e+01,
                      le:4.0588235855102539e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:58., le:6.1568629741668701e-01 }
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:18, quality:1.2134400177001953e+02,
                      le:2.5818794965744019e-03 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.2109999847412109e+02,
                      le:6.0312116146087646e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:12, quality:80., le:2.9833334684371948e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:15, quality:1.2191870117187500e+02,
                      le:2.6666667312383652e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:6.8590225219726562e+01,
                      le:1.1006419081240892e-03 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:5.5689655303955078e+01,
                      le:8.1952230539172888e-04 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:2.2133333206176758e+01,
                      le:6.0481959581375122e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:15., le:9.5812332630157471e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.2269491577148438e+02,
                      le:9.0866431593894958e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:1.1411267852783203e+02,
                      le:6.0312116146087646e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:71., le:6.4187280833721161e-02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:17, quality:1.2799264526367188e+02,
                      le:6.1111114919185638e-03 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:21, quality:7.1040817260742188e+01,
                      le:5.7712966203689575e-01 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:14., le:2.9093362390995026e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:6.7763442993164062e+01,
                      le:1.4917689561843872e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:93., le:6.2268304824829102e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:68., le:4.4444445520639420e-03 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:16, quality:1.3114285278320312e+02,
                      le:8.2222223281860352e-01 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:6.6449348449707031e+01,
                      le:5.7125624269247055e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:93., le:6.0724186897277832e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:19., le:6.0312116146087646e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:18, quality:1.2499515533447266e+02,
                      le:1.1006419081240892e-03 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:97., le:6.2220048904418945e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:21, quality:7.5400001525878906e+01,
                      le:9.3419682979583740e-01 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:7.3684211730957031e+01,
                      le:3.7592104077339172e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.7399999618530273e+01,
                      le:1.7123557627201080e-02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:5., le:6.0284036397933960e-01 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.3327433776855469e+02,
                      le:3.0034933239221573e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:7.0431190490722656e+01,
                      le:1.5186843276023865e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:6.8340209960937500e+01,
                      le:9.6499997377395630e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:5.8062271118164062e+01,
                      le:7.4008390307426453e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:5.1662651062011719e+01,
                      le:9.9630379676818848e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:7.2074623107910156e+01,
                      le:4.0563344955444336e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:67., le:5.2777778357267380e-02 }
            -
               depth: 7
               value: 0.
               norm_class_idx: 0
            -
               depth: 7
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:13., le:9.2386201024055481e-02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:14, quality:1.2066896057128906e+02,
                      le:1.2777777388691902e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:7.4156326293945312e+01,
                      le:7.7077701687812805e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:7.2555557250976562e+01,
                      le:3.9392811059951782e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:6.1363636016845703e+01,
                      le:2.0434517864487134e-05 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:2.2433332443237305e+01,
                      le:6.3483044505119324e-02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:1.8666666030883789e+01,
                      le:1.0288138687610626e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:18, quality:3., le:2.7927500195801258e-03 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:6., le:5.1372610032558441e-02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:61., le:2.6486195623874664e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:1.3066600036621094e+02,
                      le:2.8888888657093048e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:92., le:5.8767998218536377e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:8.6285713195800781e+01,
                      le:1.5970828011631966e-02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:7., le:5.3380054235458374e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:20, quality:1.3996459960937500e+02,
                      le:6.1745059490203857e-01 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:13, quality:7.6987525939941406e+01,
                      le:2.8888888657093048e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:9.4367813110351562e+01,
                      le:3.8940906524658203e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:87., le:6.2745100259780884e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:11., le:8.9827641844749451e-02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.3152154541015625e+02,
                      le:5.9809245169162750e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:6.4662651062011719e+01,
                      le:9.9666666984558105e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:83., le:5.2777778357267380e-02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:7.2565216064453125e+01,
                      le:3.4509995579719543e-01 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:23., le:5.1372610032558441e-02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:1.3514533996582031e+02,
                      le:2.8888888657093048e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:6.4189476013183594e+01,
                      le:1.7988789826631546e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:95., le:5.0512693822383881e-02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:19, quality:7.5684211730957031e+01,
                      le:9.7723454236984253e-01 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:19., le:4.7048609703779221e-02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:16, quality:1.2519685363769531e+02,
                      le:8.2222223281860352e-01 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:9.4476638793945312e+01,
                      le:3.9466911554336548e-01 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:7.6195404052734375e+01,
                      le:9.3752920627593994e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:87., le:6.1568629741668701e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:1.2638759613037109e+02,
                      le:6.1745059490203857e-01 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:129., le:5.1372610032558441e-02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:1.2133333587646484e+02,
                      le:3.7592104077339172e-01 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:132., le:6.0481959581375122e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:1.2555223846435547e+02,
                      le:6.1638712882995605e-01 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:134., le:5.1372610032558441e-02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:19, quality:1.2502155303955078e+02,
                      le:9.8517304658889771e-01 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:6.2031745910644531e+01,
                      le:1.5342729166150093e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:6.1400001525878906e+01,
                      le:3.0701659619808197e-02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:19, quality:5., le:9.6333169937133789e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:8.8084213256835938e+01,
                      le:3.9776921272277832e-01 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:7.1210525512695312e+01,
                      le:9.7388887405395508e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:19., le:4.7048609703779221e-02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:76., le:6.2745100259780884e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:1.3340740966796875e+02,
                      le:3.6666668951511383e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:6.4304763793945312e+01,
                      le:6.8249404430389404e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:105., le:6.0481959581375122e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:21, quality:1.2154582977294922e+02,
                      le:9.0956395864486694e-01 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:77., le:5.5808678269386292e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:103., le:6.2000608444213867e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:16, quality:1.3261538696289062e+02,
                      le:7.8111112117767334e-01 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:117., le:5.0181746482849121e-02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:16, quality:1.2889654541015625e+02,
                      le:7.8111112117767334e-01 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:116., le:6.0312116146087646e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:20, quality:1.2615384674072266e+02,
                      le:6.1866885423660278e-01 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:8.7967742919921875e+01,
                      le:6.2052696943283081e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:93., le:3.9469593763351440e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:20, quality:1.2622950744628906e+02,
                      le:6.1638712882995605e-01 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:7.2188682556152344e+01,
                      le:5.5555556900799274e-04 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:21, quality:6.9736267089843750e+01,
                      le:9.3206310272216797e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:5.6243904113769531e+01,
                      le:1.1926211416721344e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:82., le:5.2777778357267380e-02 }
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:16, quality:1.3130435180664062e+02,
                      le:7.8111112117767334e-01 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:7.1344085693359375e+01,
                      le:5.5555556900799274e-04 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:5.0840908050537109e+01,
                      le:2.3810947313904762e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:21, quality:5.1358024597167969e+01,
                      le:9.6182608604431152e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:81., le:6.1568629741668701e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:18, quality:1.2978572082519531e+02,
                      le:2.5818794965744019e-03 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:6.7983383178710938e+01,
                      le:7.7077701687812805e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:7.0400001525878906e+01,
                      le:3.9392811059951782e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:70., le:5.4157090187072754e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:1.6307691574096680e+01,
                      le:1.1666666716337204e-02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:26., le:5.0672743469476700e-02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:20, quality:1.3388429260253906e+02,
                      le:6.1638712882995605e-01 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:9.8281555175781250e+01,
                      le:3.9538335800170898e-01 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:103., le:6.3112747669219971e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:20, quality:1.2857142639160156e+02,
                      le:6.1745059490203857e-01 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:8.0695655822753906e+01,
                      le:3.9774239063262939e-01 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:6.3267604827880859e+01,
                      le:1.3257868587970734e-02 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:5.4278690338134766e+01,
                      le:6.5832783002406359e-04 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:61., le:6.1568629741668701e-01 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:1.2551892852783203e+02,
                      le:5.1217830181121826e-01 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:5.5714286804199219e+01,
                      le:2.3810947313904762e-02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:21, quality:56., le:7.5238645076751709e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:7., le:1.5429558698087931e-03 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:18, quality:8.6711540222167969e+01,
                      le:1.2600806076079607e-03 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:104., le:6.2220048904418945e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:21, quality:1.1500000000000000e+01,
                      le:7.5861072540283203e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:4., le:9.6130520105361938e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.3175407409667969e+02,
                      le:7.7077701687812805e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:15, quality:6.2136840820312500e+01,
                      le:4.4999998062849045e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:6.2740261077880859e+01,
                      le:1.8523541803006083e-04 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:75., le:9.4444446265697479e-02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:18., le:5.1372610032558441e-02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:21, quality:1.2394808959960938e+02,
                      le:9.3351846933364868e-01 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:7.7602409362792969e+01,
                      le:3.2795414328575134e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:18, quality:7.6103897094726562e+01,
                      le:1.2395079247653484e-03 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:4, quality:6., le:7.7479794621467590e-02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:7.3727272033691406e+01,
                      le:7.7077701687812805e-02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:11., le:4.6666666865348816e-02 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:5.5765430450439453e+01,
                      le:9.9611115455627441e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:1.3346832275390625e+02,
                      le:2.8888888657093048e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:11, quality:5.7582279205322266e+01,
                      le:5.5555556900799274e-04 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:14, quality:4.6567565917968750e+01,
                      le:5.5555556900799274e-04 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:21, quality:4.4422534942626953e+01,
                      le:9.6037071943283081e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:11, quality:7.9769233703613281e+01,
                      le:5.5555556900799274e-04 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:3, quality:26., le:1.1926211416721344e-02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.3277586364746094e+02,
                      le:2.1630847826600075e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:7.2108459472656250e+01,
                      le:6.5288704354315996e-04 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:6, quality:6.0662651062011719e+01,
                      le:3.9215688593685627e-03 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:23., le:3.9466911554336548e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:7, quality:1.2824916076660156e+02,
                      le:3.4711133688688278e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:93., le:5.2777778357267380e-02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:1, quality:7.4400001525878906e+01,
                      le:3.7592104077339172e-01 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:20, quality:2.8200000762939453e+01,
                      le:7.5246500968933105e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:4, quality:10., le:1.9744803011417389e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:16, quality:1.3185246276855469e+02,
                      le:7.8111112117767334e-01 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:122., le:5.1063366234302521e-02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:1.2099173736572266e+02,
                      le:6.4187280833721161e-02 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:1.1902816772460938e+02,
                      le:9.0684682130813599e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:16, quality:71., le:6.2166666984558105e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:18, quality:1.3295513916015625e+02,
                      le:1.2395079247653484e-03 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:93., le:6.1375612020492554e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:7.6120002746582031e+01,
                      le:4.1111111640930176e-02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:6, quality:1.9666666030883789e+01,
                      le:1.3598276302218437e-02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:20, quality:12., le:7.3804128170013428e-01 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:1.2478755187988281e+02,
                      le:2.8888888657093048e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:3, quality:5.5905883789062500e+01,
                      le:1.7988789826631546e-02 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:85., le:6.2220048904418945e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:20, quality:7.8454544067382812e+01,
                      le:6.1866885423660278e-01 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:21, quality:22., le:7.1768522262573242e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:13, quality:1.3073684692382812e+02,
                      le:3.6666668951511383e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:8.7446807861328125e+01,
                      le:6.2052696943283081e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:94., le:3.9774239063262939e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.3624444580078125e+02,
                      le:7.7069588005542755e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:7.1184211730957031e+01,
                      le:4.8760148882865906e-01 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:7.4030303955078125e+01,
                      le:6.2220048904418945e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:66., le:3.1592178344726562e-01 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:15, quality:8.3777778625488281e+01,
                      le:7.2222221642732620e-03 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:2, quality:18., le:5.9589457511901855e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:18, quality:1.2189666748046875e+02,
                      le:1.6303900629281998e-03 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:21, quality:7.2742858886718750e+01,
                      le:5.7712966203689575e-01 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:19, quality:6.3200000762939453e+01,
                      le:9.8941528797149658e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:7, quality:4.9011234283447266e+01,
                      le:3.9695959538221359e-02 }
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:4.8540229797363281e+01,
                      le:3.5536554642021656e-03 }
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:2, quality:6.2211269378662109e+01,
                      le:4.0588235855102539e-01 }
            -
               depth: 6
               value: 0.
               norm_class_idx: 0
            -
               depth: 6
               value: 1.
               norm_class_idx: 1
            -
               depth: 5
               value: 1.
               norm_class_idx: 1
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:20, quality:6.0500000000000000e+01,
                      le:6.2694066762924194e-01 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:19, quality:4., le:9.7240424156188965e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:5, quality:1.2080796813964844e+02,
                      le:7.4533961713314056e-02 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:5, quality:6.0170211791992188e+01,
                      le:9.4854524359107018e-03 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:94., le:6.1568629741668701e-01 }
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:21, quality:7.1250000000000000e+01,
                      le:9.3351846933364868e-01 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:16, quality:6.6947364807128906e+01,
                      le:7.8388887643814087e-01 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:12, quality:19., le:6.1111111193895340e-02 }
            -
               depth: 4
               value: 0.
               norm_class_idx: 0
            -
               depth: 4
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:20, quality:1.2266129302978516e+02,
                      le:6.1745059490203857e-01 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:124., le:5.0672743469476700e-02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:16, quality:1.2822413635253906e+02,
                      le:7.8833329677581787e-01 }
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:0, quality:116., le:5.0672743469476700e-02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
      -
         nodes:
            -
               depth: 0
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:18, quality:1.2963339233398438e+02,
                      le:1.1469305027276278e-03 }
            -
               depth: 1
               value: 1.
               norm_class_idx: 1
               splits:
                  - { var:1, quality:88., le:6.2220048904418945e-01 }
            -
               depth: 2
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
            -
               depth: 1
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:8.2454544067382812e+01,
                      le:9.0684682130813599e-02 }
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
               splits:
                  - { var:0, quality:22., le:5.0672743469476700e-02 }
            -
               depth: 3
               value: 0.
               norm_class_idx: 0
            -
               depth: 3
               value: 1.
               norm_class_idx: 1
            -
               depth: 2
               value: 0.
               norm_class_idx: 0
