ens3-net: 1
name: rail-hind
description: hind leg evolved on rail:hind from seed:empty (configs/quickstart.yaml with world rail:hind,
  40 generations, seed 1); best of generation 39, fitness 2.261
meta:
  evolved:
    config: configs/quickstart.yaml
    world: rail:hind
    generation: 39
    fitness: 2.261
    terms:
      body_height: 0.0723
      energy: 2.7097
      failed: 0.0
      fallen: 0.0
      forward_distance: 2.2598
      jerk: 0.4882
      mean_speed: 0.1507
      oscillation: 0.3563
      smooth_oscillation: 0.0606
      stuck: 0.0
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor}
- {id: 6, role: output, label: CTr-motor}
- {id: 7, role: output, label: FTi-motor, bias: 0.5507078193193061}
- {id: 8, role: hidden, bias: -1.419347359023801}
- {id: 9, role: hidden, bias: 0.18801981297805823}
- {id: 10, role: hidden}
- {id: 11, role: hidden, bias: -0.6386830883337042}
synapses:
- {from: 2, to: 5, weight: -1.9555977668541453}
- {from: 4, to: 5, weight: 0.07958873009916823}
- {from: 5, to: 5, weight: 0.006889653817388597}
- {from: 6, to: 5, weight: -2.3564950458972365}
- {from: 8, to: 5, weight: -1.7267202684392173}
- {from: 11, to: 5, weight: 1.084140661902747}
- {from: 1, to: 6, weight: 2.4524587284664605}
- {from: 2, to: 6, weight: -3.5030443608736626}
- {from: 4, to: 6, weight: -1.3788374233246725}
- {from: 6, to: 6, weight: 2.02175271593367}
- {from: 8, to: 6, weight: -0.33659856859639214}
- {from: 9, to: 6, weight: -0.8812663853467414}
- {from: 11, to: 6, weight: 0.7028624030022399}
- {from: 1, to: 7, weight: 1.2548732695246865}
- {from: 2, to: 7, weight: -2.1125197189335863}
- {from: 4, to: 7, weight: 1.608423916762182}
- {from: 5, to: 7, weight: 0.6377131380245727}
- {from: 8, to: 7, weight: -2.5229870096237903}
- {from: 10, to: 7, weight: -1.2377614763821467}
- {from: 1, to: 8, weight: -0.2723723382979202}
- {from: 2, to: 8, weight: -0.4580101283787126}
- {from: 3, to: 8, weight: 3.5801983693963058}
- {from: 6, to: 8, weight: 2.548254872054005}
- {from: 7, to: 8, weight: 0.49987563292938}
- {from: 9, to: 8, weight: 1.100807399879597}
- {from: 10, to: 8, weight: 0.6956036444890805}
- {from: 1, to: 9, weight: -1.4949626837867223}
- {from: 2, to: 9, weight: 0.2994168233910754}
- {from: 3, to: 9, weight: -0.7584859199857629}
- {from: 6, to: 9, weight: -1.2348040908249316}
- {from: 8, to: 9, weight: -1.6664972476103053}
- {from: 10, to: 9, weight: -0.509062896374797}
- {from: 11, to: 9, weight: 0.696886161459343}
- {from: 2, to: 10, weight: -0.2686683873226098}
- {from: 4, to: 10, weight: 0.8815192844228766}
- {from: 5, to: 10, weight: 1.6791309140503432}
- {from: 6, to: 10, weight: 0.275208353614922}
- {from: 7, to: 10, weight: -3.8403601386972674}
- {from: 8, to: 10, weight: -1.3664458698579856}
- {from: 9, to: 10, weight: -0.7395949477494126}
- {from: 2, to: 11, weight: 0.9908747186772922}
- {from: 3, to: 11, weight: -2.5452901991423658}
- {from: 6, to: 11, weight: -3.3556419779158393}
- {from: 7, to: 11, weight: -0.9431573646760577}
- {from: 10, to: 11, weight: -0.5444116202929321}
- {from: 11, to: 11, weight: 2.066039848426584}
