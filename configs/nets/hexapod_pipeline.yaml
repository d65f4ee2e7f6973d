ens3-net: 1
name: hexapod-thesis-pipeline
description: best team of the thesis pipeline's co-evolution (configs/hexapod_thesis.yaml, 25 generations)
  from the seed-1 rail legs; carries its body and steps, no tripod (docs/thesis_method.md)
meta:
  assembled:
    fore: empty-pruned
    middle: empty-pruned
    hind: empty-pruned
    coupling: coupling-ipsilateral
    mode: any
  team:
    fore: 94
    middle: 102
    hind: 88
    coupling: 79
  world: hexapod
  generation: 24
  individual: 7
  parent: null
  fitness: 0.27413822036710644
  terms:
    body_height: 0.06543472125154115
    carried_distance: 0.3503157323776831
    duty_factor: 0.6992777777777779
    energy: 17.469755747129447
    failed: 0.0
    fallen: 0.0
    forward_distance: 0.3475666355743867
    jerk: 0.2539250400352555
    joint_amplitude: 0.6931790920353667
    mean_speed: 0.023171109038292448
    oscillation: 0.33938209653883944
    paced_distance: 0.3475666355743867
    smooth_oscillation: 0.09600414391897678
    step_frequency: 0.8235854009629564
    stride_length: 0.03080884638798431
    stuck: 0.0
    support: 0.9375104803798651
    tc_amplitude: 1.0789804785358377
  pipeline: 'configs/thesis_pipeline.yaml, seed 1 (legs: the seed-1 rail legs; fore from the first rail_fore
    version)'
neurons:
- {id: 1, role: input, label: R1.TC-angle}
- {id: 2, role: input, label: R1.CTr-angle}
- {id: 3, role: input, label: R1.FTi-angle}
- {id: 4, role: input, label: R1.foot}
- {id: 5, role: input, label: R2.TC-angle}
- {id: 6, role: input, label: R2.CTr-angle}
- {id: 7, role: input, label: R2.FTi-angle}
- {id: 8, role: input, label: R2.foot}
- {id: 9, role: input, label: R3.TC-angle}
- {id: 10, role: input, label: R3.CTr-angle}
- {id: 11, role: input, label: R3.FTi-angle}
- {id: 12, role: input, label: R3.foot}
- {id: 13, role: input, label: L1.TC-angle}
- {id: 14, role: input, label: L1.CTr-angle}
- {id: 15, role: input, label: L1.FTi-angle}
- {id: 16, role: input, label: L1.foot}
- {id: 17, role: input, label: L2.TC-angle}
- {id: 18, role: input, label: L2.CTr-angle}
- {id: 19, role: input, label: L2.FTi-angle}
- {id: 20, role: input, label: L2.foot}
- {id: 21, role: input, label: L3.TC-angle}
- {id: 22, role: input, label: L3.CTr-angle}
- {id: 23, role: input, label: L3.FTi-angle}
- {id: 24, role: input, label: L3.foot}
- {id: 25, role: output, label: R1.TC-motor, bias: -0.8276179459035555}
- {id: 26, role: output, label: R1.CTr-motor, bias: -0.7590088077819728}
- {id: 27, role: output, label: R1.FTi-motor, bias: 2.024125451008768}
- {id: 28, role: output, label: R2.TC-motor, bias: 0.2252326470421566}
- {id: 29, role: output, label: R2.CTr-motor, bias: -0.7694219207149671}
- {id: 30, role: output, label: R2.FTi-motor, bias: 1.67268505350706}
- {id: 31, role: output, label: R3.TC-motor, bias: 0.2591020072274068}
- {id: 32, role: output, label: R3.CTr-motor, bias: -0.24968053743058347}
- {id: 33, role: output, label: R3.FTi-motor, bias: 0.7725569726509729}
- {id: 34, role: output, label: L1.TC-motor, bias: -0.8276179459035555}
- {id: 35, role: output, label: L1.CTr-motor, bias: -0.7590088077819728}
- {id: 36, role: output, label: L1.FTi-motor, bias: 2.024125451008768}
- {id: 37, role: output, label: L2.TC-motor, bias: 0.2252326470421566}
- {id: 38, role: output, label: L2.CTr-motor, bias: -0.7694219207149671}
- {id: 39, role: output, label: L2.FTi-motor, bias: 1.67268505350706}
- {id: 40, role: output, label: L3.TC-motor, bias: 0.2591020072274068}
- {id: 41, role: output, label: L3.CTr-motor, bias: -0.24968053743058347}
- {id: 42, role: output, label: L3.FTi-motor, bias: 0.7725569726509729}
- {id: 43, role: hidden, label: R1.iface-1, protected: true}
- {id: 44, role: hidden, label: R1.iface-2, protected: true}
- {id: 45, role: hidden, label: R2.8, bias: 0.2694153749133301}
- {id: 46, role: hidden, label: R2.9, bias: 0.4667423722901513}
- {id: 47, role: hidden, label: R2.iface-1, protected: true}
- {id: 48, role: hidden, label: R2.iface-2, protected: true}
- {id: 49, role: hidden, label: R3.iface-1, protected: true}
- {id: 50, role: hidden, label: R3.iface-2, protected: true}
- {id: 51, role: hidden, label: L1.iface-1, protected: true}
- {id: 52, role: hidden, label: L1.iface-2, protected: true}
- {id: 53, role: hidden, label: L2.8, bias: 0.2694153749133301}
- {id: 54, role: hidden, label: L2.9, bias: 0.4667423722901513}
- {id: 55, role: hidden, label: L2.iface-1, protected: true}
- {id: 56, role: hidden, label: L2.iface-2, protected: true}
- {id: 57, role: hidden, label: L3.iface-1, protected: true}
- {id: 58, role: hidden, label: L3.iface-2, protected: true}
synapses:
- {from: 1, to: 25, weight: 0.0801297938475315}
- {from: 2, to: 25, weight: -0.9877917712705536}
- {from: 3, to: 25, weight: -0.9434120723701851}
- {from: 4, to: 25, weight: 5.928460389801944}
- {from: 43, to: 25, weight: -0.5662932571324185}
- {from: 44, to: 25, weight: -2.145391279262732}
- {from: 1, to: 26, weight: 8.32553483950919}
- {from: 2, to: 26, weight: 1.6787446171991274}
- {from: 4, to: 26, weight: -1.0567631176131382}
- {from: 25, to: 26, weight: -0.7165668950851849}
- {from: 27, to: 26, weight: -1.8132460805946127}
- {from: 44, to: 26, weight: -0.5680587491188511}
- {from: 1, to: 27, weight: -1.9855570441026646}
- {from: 3, to: 27, weight: 1.9509921986641634}
- {from: 25, to: 27, weight: 0.8900324018713744}
- {from: 27, to: 27, weight: -0.18043372611836844}
- {from: 43, to: 27, weight: 0.17936984255822572}
- {from: 44, to: 27, weight: 1.0672884011773345}
- {from: 5, to: 28, weight: -0.5717852143028156}
- {from: 6, to: 28, weight: -0.9401936268378682}
- {from: 30, to: 28, weight: -0.49043692777808867}
- {from: 45, to: 28, weight: -2.4821182281062706}
- {from: 46, to: 28, weight: 0.6424108561823069}
- {from: 47, to: 28, weight: -0.18891218810230687}
- {from: 48, to: 28, weight: 0.9524577839952219}
- {from: 5, to: 29, weight: 0.9760132782845095}
- {from: 6, to: 29, weight: -0.6062586957575028}
- {from: 8, to: 29, weight: -0.3429376948395325}
- {from: 28, to: 29, weight: 2.1873243435575023}
- {from: 29, to: 29, weight: 1.176552885286765}
- {from: 30, to: 29, weight: 0.6604870528231115}
- {from: 45, to: 29, weight: -1.2811284208560343}
- {from: 46, to: 29, weight: -1.376800261344476}
- {from: 47, to: 29, weight: -1.5278735075601948}
- {from: 48, to: 29, weight: 0.0}
- {from: 6, to: 30, weight: 2.3792205946468745}
- {from: 8, to: 30, weight: 4.12655696896794}
- {from: 28, to: 30, weight: -1.4263001922375538}
- {from: 45, to: 30, weight: -0.5766189716522713}
- {from: 46, to: 30, weight: -0.23428887036698628}
- {from: 47, to: 30, weight: 0.0}
- {from: 48, to: 30, weight: 0.014881013353175892}
- {from: 9, to: 31, weight: 0.8795192859704866}
- {from: 10, to: 31, weight: -1.9093768507186681}
- {from: 11, to: 31, weight: -0.7502648909027194}
- {from: 12, to: 31, weight: 2.500596621470819}
- {from: 31, to: 31, weight: 1.6462024978847931}
- {from: 33, to: 31, weight: -0.6290287499941546}
- {from: 49, to: 31, weight: 0.0}
- {from: 9, to: 32, weight: 0.8506215460354813}
- {from: 11, to: 32, weight: -0.9374988923189502}
- {from: 12, to: 32, weight: -1.4767303075113418}
- {from: 31, to: 32, weight: 3.8294102823518976}
- {from: 32, to: 32, weight: -1.6773787646081713}
- {from: 33, to: 32, weight: 0.7509491591504752}
- {from: 49, to: 32, weight: -1.0089100180900614}
- {from: 50, to: 32, weight: 1.1673120078791634}
- {from: 9, to: 33, weight: 3.267876872385975}
- {from: 10, to: 33, weight: -0.5500449250219628}
- {from: 12, to: 33, weight: 4.391271540975876}
- {from: 31, to: 33, weight: 0.012149464550311628}
- {from: 32, to: 33, weight: -0.6251802686136245}
- {from: 33, to: 33, weight: 0.8219782168707741}
- {from: 49, to: 33, weight: 0.13941543796725697}
- {from: 50, to: 33, weight: 3.1940060542807176}
- {from: 13, to: 34, weight: 0.0801297938475315}
- {from: 14, to: 34, weight: -0.9877917712705536}
- {from: 15, to: 34, weight: -0.9434120723701851}
- {from: 16, to: 34, weight: 5.928460389801944}
- {from: 51, to: 34, weight: -0.5662932571324185}
- {from: 52, to: 34, weight: -2.145391279262732}
- {from: 13, to: 35, weight: 8.32553483950919}
- {from: 14, to: 35, weight: 1.6787446171991274}
- {from: 16, to: 35, weight: -1.0567631176131382}
- {from: 34, to: 35, weight: -0.7165668950851849}
- {from: 36, to: 35, weight: -1.8132460805946127}
- {from: 52, to: 35, weight: -0.5680587491188511}
- {from: 13, to: 36, weight: -1.9855570441026646}
- {from: 15, to: 36, weight: 1.9509921986641634}
- {from: 34, to: 36, weight: 0.8900324018713744}
- {from: 36, to: 36, weight: -0.18043372611836844}
- {from: 51, to: 36, weight: 0.17936984255822572}
- {from: 52, to: 36, weight: 1.0672884011773345}
- {from: 17, to: 37, weight: -0.5717852143028156}
- {from: 18, to: 37, weight: -0.9401936268378682}
- {from: 39, to: 37, weight: -0.49043692777808867}
- {from: 53, to: 37, weight: -2.4821182281062706}
- {from: 54, to: 37, weight: 0.6424108561823069}
- {from: 55, to: 37, weight: -0.18891218810230687}
- {from: 56, to: 37, weight: 0.9524577839952219}
- {from: 17, to: 38, weight: 0.9760132782845095}
- {from: 18, to: 38, weight: -0.6062586957575028}
- {from: 20, to: 38, weight: -0.3429376948395325}
- {from: 37, to: 38, weight: 2.1873243435575023}
- {from: 38, to: 38, weight: 1.176552885286765}
- {from: 39, to: 38, weight: 0.6604870528231115}
- {from: 53, to: 38, weight: -1.2811284208560343}
- {from: 54, to: 38, weight: -1.376800261344476}
- {from: 55, to: 38, weight: -1.5278735075601948}
- {from: 56, to: 38, weight: 0.0}
- {from: 18, to: 39, weight: 2.3792205946468745}
- {from: 20, to: 39, weight: 4.12655696896794}
- {from: 37, to: 39, weight: -1.4263001922375538}
- {from: 53, to: 39, weight: -0.5766189716522713}
- {from: 54, to: 39, weight: -0.23428887036698628}
- {from: 55, to: 39, weight: 0.0}
- {from: 56, to: 39, weight: 0.014881013353175892}
- {from: 21, to: 40, weight: 0.8795192859704866}
- {from: 22, to: 40, weight: -1.9093768507186681}
- {from: 23, to: 40, weight: -0.7502648909027194}
- {from: 24, to: 40, weight: 2.500596621470819}
- {from: 40, to: 40, weight: 1.6462024978847931}
- {from: 42, to: 40, weight: -0.6290287499941546}
- {from: 57, to: 40, weight: 0.0}
- {from: 21, to: 41, weight: 0.8506215460354813}
- {from: 23, to: 41, weight: -0.9374988923189502}
- {from: 24, to: 41, weight: -1.4767303075113418}
- {from: 40, to: 41, weight: 3.8294102823518976}
- {from: 41, to: 41, weight: -1.6773787646081713}
- {from: 42, to: 41, weight: 0.7509491591504752}
- {from: 57, to: 41, weight: -1.0089100180900614}
- {from: 58, to: 41, weight: 1.1673120078791634}
- {from: 21, to: 42, weight: 3.267876872385975}
- {from: 22, to: 42, weight: -0.5500449250219628}
- {from: 24, to: 42, weight: 4.391271540975876}
- {from: 40, to: 42, weight: 0.012149464550311628}
- {from: 41, to: 42, weight: -0.6251802686136245}
- {from: 42, to: 42, weight: 0.8219782168707741}
- {from: 57, to: 42, weight: 0.13941543796725697}
- {from: 58, to: 42, weight: 3.1940060542807176}
- {from: 5, to: 43, weight: 0.24073668792710423}
- {from: 6, to: 43, weight: 0.7655220323146913}
- {from: 7, to: 43, weight: 1.5990849145408494}
- {from: 12, to: 43, weight: -1.3491583448150708}
- {from: 13, to: 43, weight: -0.008371862264005964}
- {from: 17, to: 43, weight: -1.3132242490501023}
- {from: 20, to: 43, weight: 1.021642408599201}
- {from: 23, to: 43, weight: -1.7748266993869857}
- {from: 5, to: 44, weight: 0.05680408004621988}
- {from: 6, to: 44, weight: -0.19739962653497767}
- {from: 7, to: 44, weight: 2.3764511173683793}
- {from: 8, to: 44, weight: -0.23415907179308404}
- {from: 11, to: 44, weight: -0.02967903040152456}
- {from: 15, to: 44, weight: 1.516698987076173}
- {from: 17, to: 44, weight: -0.3616564317730806}
- {from: 19, to: 44, weight: -1.56950244949318}
- {from: 20, to: 44, weight: 0.6370398501804522}
- {from: 24, to: 44, weight: 1.0845932083864114}
- {from: 6, to: 45, weight: 1.464835167202322}
- {from: 7, to: 45, weight: 1.2420642746835817}
- {from: 8, to: 45, weight: -0.34405592520667627}
- {from: 46, to: 45, weight: -0.6070678458840044}
- {from: 47, to: 45, weight: 0.046278473066139574}
- {from: 48, to: 45, weight: -0.06457407226233099}
- {from: 6, to: 46, weight: 0.9164242502022781}
- {from: 7, to: 46, weight: -2.2372991121668617}
- {from: 28, to: 46, weight: -3.1610969965274}
- {from: 29, to: 46, weight: -4.423597811310261}
- {from: 30, to: 46, weight: 2.0352765991383537}
- {from: 46, to: 46, weight: 0.5927108792517742}
- {from: 47, to: 46, weight: 2.140475836224405}
- {from: 48, to: 46, weight: 1.2485199266657403}
- {from: 2, to: 47, weight: 2.746818381669182}
- {from: 4, to: 47, weight: 1.0094682592707223}
- {from: 12, to: 47, weight: 1.7212802858583944}
- {from: 15, to: 47, weight: -0.0339406813504457}
- {from: 16, to: 47, weight: 1.92303177668537}
- {from: 17, to: 47, weight: 0.2529914045122791}
- {from: 19, to: 47, weight: 1.4855795167673194}
- {from: 20, to: 47, weight: -0.701321246112327}
- {from: 23, to: 47, weight: -0.570227761882139}
- {from: 1, to: 48, weight: 0.0010319628998106678}
- {from: 3, to: 48, weight: 1.8387198711741646}
- {from: 12, to: 48, weight: 1.0}
- {from: 14, to: 48, weight: 0.39401553559012664}
- {from: 15, to: 48, weight: -1.7058093806608352}
- {from: 16, to: 48, weight: -0.2788993313259335}
- {from: 19, to: 48, weight: 0.9095370422309194}
- {from: 20, to: 48, weight: 0.9547421379126684}
- {from: 21, to: 48, weight: 0.9846338021469013}
- {from: 23, to: 48, weight: -0.7050285819906792}
- {from: 1, to: 49, weight: -0.9978334873000977}
- {from: 2, to: 49, weight: 1.2549415075491974}
- {from: 5, to: 49, weight: -0.9998940390498802}
- {from: 6, to: 49, weight: 0.11305623296451145}
- {from: 7, to: 49, weight: 0.041892610413220614}
- {from: 8, to: 49, weight: 1.0477313438841511}
- {from: 13, to: 49, weight: 0.8608615725601689}
- {from: 17, to: 49, weight: 0.7218725128313526}
- {from: 19, to: 49, weight: -1.947419852219855}
- {from: 20, to: 49, weight: -1.506402455190876}
- {from: 23, to: 49, weight: 1.6015326255067013}
- {from: 24, to: 49, weight: -0.7701599292048849}
- {from: 1, to: 50, weight: 0.8223614997328093}
- {from: 4, to: 50, weight: -0.9484247295839618}
- {from: 7, to: 50, weight: -1.054600974340068}
- {from: 8, to: 50, weight: -0.022418263843002606}
- {from: 13, to: 50, weight: 0.006088145911020609}
- {from: 14, to: 50, weight: 0.030076319240167182}
- {from: 15, to: 50, weight: 0.9329521701935024}
- {from: 16, to: 50, weight: 1.1545419209758576}
- {from: 21, to: 50, weight: -0.24314609687374908}
- {from: 22, to: 50, weight: -0.49053181471694657}
- {from: 23, to: 50, weight: -0.6955434825598358}
- {from: 24, to: 50, weight: -1.1924133529471772}
- {from: 1, to: 51, weight: -0.7505441840896651}
- {from: 2, to: 51, weight: -0.3018892952685697}
- {from: 3, to: 51, weight: 0.5812553364543426}
- {from: 4, to: 51, weight: -2.2440284615330555}
- {from: 5, to: 51, weight: -2.6698013423294262}
- {from: 6, to: 51, weight: 0.019511146011688685}
- {from: 10, to: 51, weight: 0.27075372726435953}
- {from: 11, to: 51, weight: -4.156513384466596}
- {from: 17, to: 51, weight: -0.6893933443166511}
- {from: 18, to: 51, weight: -1.0093571933228072}
- {from: 19, to: 51, weight: -1.4300402338727207}
- {from: 21, to: 51, weight: -0.4954450505107387}
- {from: 2, to: 52, weight: -1.481983804189095}
- {from: 4, to: 52, weight: -1.2935647702704571}
- {from: 5, to: 52, weight: -0.5182442086548424}
- {from: 8, to: 52, weight: 0.036759340497350024}
- {from: 9, to: 52, weight: 1.8450882929815795}
- {from: 10, to: 52, weight: 1.1454913709218129}
- {from: 20, to: 52, weight: 1.022897226200171}
- {from: 22, to: 52, weight: 0.038609787545908714}
- {from: 18, to: 53, weight: 1.464835167202322}
- {from: 19, to: 53, weight: 1.2420642746835817}
- {from: 20, to: 53, weight: -0.34405592520667627}
- {from: 54, to: 53, weight: -0.6070678458840044}
- {from: 55, to: 53, weight: 0.046278473066139574}
- {from: 56, to: 53, weight: -0.06457407226233099}
- {from: 18, to: 54, weight: 0.9164242502022781}
- {from: 19, to: 54, weight: -2.2372991121668617}
- {from: 37, to: 54, weight: -3.1610969965274}
- {from: 38, to: 54, weight: -4.423597811310261}
- {from: 39, to: 54, weight: 2.0352765991383537}
- {from: 54, to: 54, weight: 0.5927108792517742}
- {from: 55, to: 54, weight: 2.140475836224405}
- {from: 56, to: 54, weight: 1.2485199266657403}
- {from: 1, to: 55, weight: 0.4541028629839503}
- {from: 2, to: 55, weight: -0.2823531478005555}
- {from: 3, to: 55, weight: -1.2314112794193177}
- {from: 4, to: 55, weight: -0.8081992345887256}
- {from: 9, to: 55, weight: 2.463336252063417}
- {from: 13, to: 55, weight: 1.3406033489635376}
- {from: 16, to: 55, weight: 1.5422240238086853}
- {from: 21, to: 55, weight: 0.17012691907871552}
- {from: 2, to: 56, weight: 1.4487212406955314}
- {from: 3, to: 56, weight: -1.6249258388070174}
- {from: 4, to: 56, weight: -0.2630676273402614}
- {from: 5, to: 56, weight: -1.1715781905017302}
- {from: 14, to: 56, weight: -0.6013373037446526}
- {from: 15, to: 56, weight: 0.43759732846519195}
- {from: 16, to: 56, weight: -0.30447371482975294}
- {from: 24, to: 56, weight: 1.0}
- {from: 1, to: 57, weight: 1.383148635581937}
- {from: 2, to: 57, weight: -2.7293627228593156}
- {from: 3, to: 57, weight: -0.4432829733767958}
- {from: 9, to: 57, weight: -3.2203830976864563}
- {from: 13, to: 57, weight: 0.44797006462450467}
- {from: 14, to: 57, weight: -0.559551284687298}
- {from: 15, to: 57, weight: 0.8437901636368257}
- {from: 17, to: 57, weight: 0.4953711544898995}
- {from: 20, to: 57, weight: 0.6885745104045833}
- {from: 1, to: 58, weight: 0.3223911290275048}
- {from: 2, to: 58, weight: 1.886324622740309}
- {from: 4, to: 58, weight: -1.5697037368875555}
- {from: 5, to: 58, weight: -2.6014808252776733}
- {from: 7, to: 58, weight: 1.4067419382707158}
- {from: 10, to: 58, weight: 0.6820296496938422}
- {from: 11, to: 58, weight: 0.5867394395318752}
- {from: 13, to: 58, weight: 1.4159149369344242}
- {from: 17, to: 58, weight: -1.2593130481579338}
- {from: 18, to: 58, weight: -0.28783627466583217}
- {from: 19, to: 58, weight: -1.0987130774398206}
- {from: 20, to: 58, weight: 0.14283701064810372}
